# Stage 4: one rule per figure of the registry (nsos.figures), named fig01 ... fig14, each reading
# only its own table (and fit) and the config keys its plot declares; its code param hashes the
# shared style and its own plot module.


for fig in FIGURES:

    rule:
        name:
            fig.key
        input:
            **fig.inputs(),
            provenance=PROVENANCE,
        output:
            pdf=fig.outputs()["pdf"],
            png=report(
                fig.outputs()["png"],
                caption="../report/figure.rst",
                category=f"Fig. {fig.number}",
            ),
        log:
            f"logs/figures/{fig.name}.log",
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            figure=fig.name,
            spec=nsfigures.plot_config(fig, config),
            caption=fig.caption,
            code=plot_hash(fig),
        script:
            "../scripts/figure.py"
