# nsos: the two commands of the README plus a few helpers.  Everything runs from a local venv that
# the first target creates by itself.
VENV ?= .venv
PY := $(VENV)/bin/python
SNAKEMAKE := $(VENV)/bin/snakemake
export NUMBA_CACHE_DIR ?= $(CURDIR)/.numba_cache
JOBS ?= 2

.PHONY: venv test test-unit layers figures variants docs-variants followup docs-followup vdr docs-vdr theory docs-theory figures-ci figures-from-tables docs-figures report lint format bench estimate calibrate clean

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

## make followup: the follow-up study — synchronized flow, the open road (results/followup/, paper_figures/followup/)
followup: venv
	$(SNAKEMAKE) -j$(JOBS) followup

## make docs-followup: the follow-up run, its report, JSON and figures copied under docs/followup (committed)
docs-followup: followup
	mkdir -p docs/followup
	cp results/followup/followup.md results/followup/followup.json docs/followup/
	cp paper_figures/followup/*.png docs/followup/

## make vdr: the slow-to-start study — hysteresis, metastability under overtaking (results/vdr/, paper_figures/vdr/)
vdr: venv
	$(SNAKEMAKE) -j$(JOBS) vdr

## make docs-vdr: the slow-to-start run, its report, JSON and figures copied under docs/vdr (committed)
docs-vdr: vdr
	mkdir -p docs/vdr
	cp results/vdr/vdr.md results/vdr/vdr.json docs/vdr/
	cp paper_figures/vdr/*.png docs/vdr/

## make theory: the n-cluster approximation against all's fundamental diagrams (results/theory/, paper_figures/theory/)
theory: venv
	$(SNAKEMAKE) -j$(JOBS) theory

## make docs-theory: the theory's comparison and figures copied under docs/theory (committed)
docs-theory: theory
	mkdir -p docs/theory
	cp results/theory/theory.md results/theory/theory.csv docs/theory/
	cp paper_figures/theory/*.png docs/theory/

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

## make calibrate: the cost model's constants (src/nsos/costmodel.json) from the benchmark records of the last run
calibrate: venv
	$(VENV)/bin/nsos calibrate --configfile config.yaml --benchmarks results/benchmarks

clean:
	rm -rf results paper_figures .snakemake report.html
