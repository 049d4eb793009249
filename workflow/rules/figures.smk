# Stage 4: one rule per figure, each reading only its own table (and fit).  Figures carry the
# seed-to-seed standard errors; PLOT_HASH reruns them all when the shared style changes.


rule fig01:
    output:
        pdf="paper_figures/fig01_mechanism.pdf",
        png=report(
            "paper_figures/fig01_mechanism.png",
            caption="../report/fig01.rst",
            category="Fig. 1",
        ),
    log:
        "logs/figures/fig01_mechanism.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig01.py"


rule fig02:
    input:
        table="results/tables/fig02_spacetime.csv",
    output:
        pdf="paper_figures/fig02_spacetime.pdf",
        png=report(
            "paper_figures/fig02_spacetime.png",
            caption="../report/fig02.rst",
            category="Fig. 2",
        ),
    log:
        "logs/figures/fig02_spacetime.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig02.py"


rule fig03:
    input:
        table="results/tables/fig03_fundamental_q.csv",
    output:
        pdf="paper_figures/fig03_fundamental_q.pdf",
        png=report(
            "paper_figures/fig03_fundamental_q.png",
            caption="../report/fig03.rst",
            category="Fig. 3",
        ),
    log:
        "logs/figures/fig03_fundamental_q.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig03.py"


rule fig04:
    input:
        table="results/tables/fig04_fundamental_vmax.csv",
    output:
        pdf="paper_figures/fig04_fundamental_vmax.pdf",
        png=report(
            "paper_figures/fig04_fundamental_vmax.png",
            caption="../report/fig04.rst",
            category="Fig. 4",
        ),
    log:
        "logs/figures/fig04_fundamental_vmax.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
        spec=config["figures"]["fig04"],
    script:
        "../scripts/fig04.py"


rule fig05:
    input:
        table="results/tables/fig05_success_q.csv",
    output:
        pdf="paper_figures/fig05_success_q.pdf",
        png=report(
            "paper_figures/fig05_success_q.png",
            caption="../report/fig05.rst",
            category="Fig. 5",
        ),
    log:
        "logs/figures/fig05_success_q.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
        obs="S",
    script:
        "../scripts/fig_curves.py"


rule fig06:
    input:
        table="results/tables/fig06_success_p.csv",
    output:
        pdf="paper_figures/fig06_success_p.pdf",
        png=report(
            "paper_figures/fig06_success_p.png",
            caption="../report/fig06.rst",
            category="Fig. 6",
        ),
    log:
        "logs/figures/fig06_success_p.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
        obs="S",
    script:
        "../scripts/fig_curves.py"


rule fig07:
    input:
        table="results/tables/fig07_order_q.csv",
    output:
        pdf="paper_figures/fig07_order_q.pdf",
        png=report(
            "paper_figures/fig07_order_q.png",
            caption="../report/fig07.rst",
            category="Fig. 7",
        ),
    log:
        "logs/figures/fig07_order_q.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
        obs="m",
    script:
        "../scripts/fig_curves.py"


rule fig08:
    input:
        table="results/tables/fig08_order_success.csv",
    output:
        pdf="paper_figures/fig08_order_success.pdf",
        png=report(
            "paper_figures/fig08_order_success.png",
            caption="../report/fig08.rst",
            category="Fig. 8",
        ),
    log:
        "logs/figures/fig08_order_success.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig08.py"


rule fig09:
    input:
        table="results/tables/fig09_relaxation_det.csv",
        fit="results/analysis/fig09_relaxation_det_fit.csv",
    output:
        pdf="paper_figures/fig09_relaxation_det.pdf",
        png=report(
            "paper_figures/fig09_relaxation_det.png",
            caption="../report/fig09.rst",
            category="Fig. 9",
        ),
    log:
        "logs/figures/fig09_relaxation_det.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig09.py"


rule fig10:
    input:
        table="results/tables/fig10_relaxation_nsos.csv",
    output:
        pdf="paper_figures/fig10_relaxation_nsos.pdf",
        png=report(
            "paper_figures/fig10_relaxation_nsos.png",
            caption="../report/fig10.rst",
            category="Fig. 10",
        ),
    log:
        "logs/figures/fig10_relaxation_nsos.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig10.py"


rule fig11:
    input:
        table="results/tables/fig11_correlation.csv",
    output:
        pdf="paper_figures/fig11_correlation.pdf",
        png=report(
            "paper_figures/fig11_correlation.png",
            caption="../report/fig11.rst",
            category="Fig. 11",
        ),
    log:
        "logs/figures/fig11_correlation.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
        spec=config["figures"]["fig11"],
    script:
        "../scripts/fig11.py"


rule fig12:
    input:
        table="results/tables/fig12_corr_length_q.csv",
        fit="results/analysis/fig12_corr_length_q_fit.csv",
    output:
        pdf="paper_figures/fig12_corr_length_q.pdf",
        png=report(
            "paper_figures/fig12_corr_length_q.png",
            caption="../report/fig12.rst",
            category="Fig. 12",
        ),
    log:
        "logs/figures/fig12_corr_length_q.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig12.py"


rule fig13:
    input:
        table="results/tables/fig13_corr_length_rho.csv",
        fit="results/analysis/fig13_corr_length_rho_fit.csv",
    output:
        pdf="paper_figures/fig13_corr_length_rho.pdf",
        png=report(
            "paper_figures/fig13_corr_length_rho.png",
            caption="../report/fig13.rst",
            category="Fig. 13",
        ),
    log:
        "logs/figures/fig13_corr_length_rho.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig13.py"


rule fig14:
    input:
        table="results/tables/fig14_corr_length_max.csv",
        fit="results/analysis/fig14_corr_length_max_fit.csv",
    output:
        pdf="paper_figures/fig14_corr_length_max.pdf",
        png=report(
            "paper_figures/fig14_corr_length_max.png",
            caption="../report/fig14.rst",
            category="Fig. 14",
        ),
    log:
        "logs/figures/fig14_corr_length_max.log",
    conda:
        "../envs/nsos.yaml"
    params:
        code=PLOT_HASH,
    script:
        "../scripts/fig14.py"
