# notebooks/01_derivation.ipynb for `make figures`: writes figures/errata.md and figures/errata.csv
# (the errata table of Section 2 at the default pt-BR reading).
model: derived
reading: pt-BR
output_dir: figures
