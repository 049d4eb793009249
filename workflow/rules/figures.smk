# Stage 4: one rule per figure of the registry (nsos.drawing.figures), named fig01 ... fig14, each reading
# only its own table (and fit) and the config keys its plot declares; its code param hashes the
# shared style and its own plot module.  A figure drawn from simulations takes the reading's
# output prefix {variant} (nsos.point.paths): "" for `all`, variants/<reading>/ for `variants`.


for fig in FIGURES:
    fig_variant = "{variant}" if fig.per_reading else ""

    rule:
        name:
            fig.key
        input:
            **fig.inputs(fig_variant),
            provenance=paths.PROVENANCE,
        output:
            pdf=fig.outputs(fig_variant)["pdf"],
            png=report(
                fig.outputs(fig_variant)["png"],
                caption="../report/figure.rst",
                category=f"Fig. {fig.number}",
            ),
        log:
            paths.log("figures", fig_variant + fig.name),
        benchmark:
            paths.benchmark("figure", fig_variant + fig.name)
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            figure=fig.name,
            spec=WF.plot_params(fig),
            caption=fig.caption,
            code=WF.plot_hash(fig),
        script:
            "../scripts/figure.py"
