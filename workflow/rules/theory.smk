# Not part of `all`: the theory beside the simulations (config theory; docs/theory.md) — the
# n-cluster approximation of NS and NSOS at the densities of every curve of Figs. 3 and 4, read
# from all's tables.  Its logic is nsos.theory's: one job per curve, one job the comparison
# (theory.md, theory.csv), one job per figure.


rule warm_numba_theory:
    output:
        touch(paths.warm_flag(WF.theory_hash, "theory")),
    log:
        paths.log("theory", "warm_numba"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        code=WF.theory_hash,
    script:
        "../scripts/theory_warm.py"


for _vmax, _p, _q, _curve in WF.theory_curves():

    rule:
        name:
            f"theory_curve_v{_vmax}_p{_p:g}_q{_q:g}".replace(".", "_")
        input:
            tables=WF.theory_tables(),
            warm=paths.warm_flag(WF.theory_hash, "theory"),
        output:
            _curve,
        log:
            paths.log("theory", f"curve_v{_vmax}_p{_p:g}_q{_q:g}"),
        conda:
            "../envs/nsos.yaml"
        params:
            vmax=_vmax,
            p=_p,
            q=_q,
            rule=config["rule"],
            theory=WF.study_config("theory"),
            code=WF.theory_hash,
        script:
            "../scripts/theory_curve.py"


rule theory_report:
    input:
        curves=[c for *_, c in WF.theory_curves()],
        provenance=paths.PROVENANCE,
    output:
        report=paths.THEORY_REPORT,
        table=paths.THEORY_TABLE,
    log:
        paths.log("theory", "report"),
    localrule: True
    conda:
        "../envs/nsos.yaml"
    params:
        theory=WF.study_config("theory"),
        vmax=config["vmax"],
        rule=config["rule"],
        code=WF.theory_hash,
    script:
        "../scripts/theory_report.py"


for _name in WF.theory_figure_names():

    rule:
        name:
            f"theory_figure_{_name}"
        input:
            curves=[c for *_, c in WF.theory_curves()],
            provenance=paths.PROVENANCE,
        output:
            pdf=paths.theory_figure(_name, "pdf"),
            png=paths.theory_figure(_name, "png"),
        log:
            paths.log("theory", f"figure_{_name}"),
        localrule: True
        conda:
            "../envs/nsos.yaml"
        params:
            name=_name,
            code=WF.theory_plot_hash,
        script:
            "../scripts/theory_figure.py"


rule theory:
    input:
        WF.theory_targets(),
    localrule: True
