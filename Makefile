# nsos: the two commands of the README plus a few helpers.  Everything runs from a local venv that
# the first target creates by itself.
VENV ?= .venv
PY := $(VENV)/bin/python
SNAKEMAKE := $(VENV)/bin/snakemake
# a cache per version of the package (as the workflow's): numba does not notice that a type's module moved
VERSION := $(shell sed -n 's/^__version__ = "\(.*\)"/\1/p' src/nsos/_version.py)
export NUMBA_CACHE_DIR ?= $(CURDIR)/.numba_cache/$(VERSION)
JOBS ?= 2

.PHONY: venv test test-unit layers figures variants docs-variants figures-ci figures-from-tables docs-figures report lint format bench estimate calibrate clean

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt pyproject.toml
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r requirements.txt
	$(PY) -m pip install -q --no-deps -e .
	touch $@

## make test: the layers contract (pyproject.toml), unit tests, workflow tests and the reduced workflow end to end
test: venv layers
	$(PY) -m pytest -q

test-unit: venv layers
	$(PY) -m pytest -q -m "not workflow"

## make layers: no upward import and no cycle in src/nsos (import-linter, [tool.importlinter] in pyproject.toml)
layers: venv
	$(VENV)/bin/lint-imports

## make figures: every figure of the paper at paper fidelity (config.yaml)
figures: venv
	$(SNAKEMAKE) -j$(JOBS) all

## make variants: the claims under the other readings of rule 2(II) (results/variants.md, paper_figures/variants/)
variants: venv
	$(SNAKEMAKE) -j$(JOBS) variants

## make docs-variants: the variants run, its table and figures copied under docs/variants (committed)
docs-variants: variants
	mkdir -p docs/variants
	cp results/variants.md docs/variants/variants.md
	for d in paper_figures/variants/*/; do r=$$(basename $$d); \
	  for f in $$d*.png; do cp $$f docs/variants/$$(basename $$f .png)_$$r.png; done; done

## make study-<name>: a study beyond the paper (nsos.studies: followup, vdr, theory, jams; snakemake -j2 <name>)
study-%: venv
	$(SNAKEMAKE) -j$(JOBS) $*

## make docs-<name>: a study's run, then its report's files and figures copied under docs/<name> (committed;
## nsos publish <name>)
docs-%: venv
	$(SNAKEMAKE) -j$(JOBS) $*
	$(PY) -m nsos publish $*

figures-ci: venv
	$(SNAKEMAKE) -j$(JOBS) --configfile=config/ci.yaml all

## make figures-from-tables: all figures and the report from the published tables (docs/results), no simulation
figures-from-tables: venv
	$(VENV)/bin/nsos render --from docs/results

## make docs-figures: the full run, then its tables, PNGs and report copied under docs/ (committed)
docs-figures: figures
	mkdir -p docs/figures docs/results/tables docs/results/analysis
	cp paper_figures/*.png docs/figures/
	cp results/reproduction.md docs/reproduction.md
	cp results/claims.json docs/claims.json
	cp results/tables/*.csv results/tables/provenance.json docs/results/tables/
	cp results/analysis/*.csv docs/results/analysis/
	$(PY) -c "from nsos import report; report.update_readme('README.md', 'docs/claims.json')"

report: venv
	$(SNAKEMAKE) -j$(JOBS) all
	$(SNAKEMAKE) --report report.html

lint: venv
	$(SNAKEMAKE) --lint
	$(VENV)/bin/snakefmt --check Snakefile workflow/rules

format: venv
	$(VENV)/bin/snakefmt Snakefile workflow/rules

bench: venv
	$(VENV)/bin/nsos bench

estimate: venv
	$(VENV)/bin/nsos estimate --configfile config.yaml

## make calibrate: the cost model's constants (src/nsos/planning/costmodel.json) from the benchmark records of the last run
calibrate: venv
	$(VENV)/bin/nsos calibrate --configfile config.yaml --benchmarks results/benchmarks

clean:
	rm -rf results paper_figures .snakemake report.html
