# notebooks/00_model.ipynb as `make figures` runs it.
reading: pt-BR
speed: 60.0
model: paper
overrides: {}
output_dir: figures
