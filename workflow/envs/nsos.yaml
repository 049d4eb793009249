# Software of every rule, for `snakemake --sdm conda` (optional: the README's set-up uses the
# project's .venv instead).  Same pins as requirements.txt; the nsos package itself is installed
# from this checkout.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - numba==0.68.1
      - llvmlite==0.50.0
      - pandas==3.1.2
      - scipy==1.17.1
      - matplotlib==3.11.2
      - seaborn==0.13.2
      - PyYAML==6.0.4
      - -e ../..
