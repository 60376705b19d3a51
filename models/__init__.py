"""Package data: the project's NAO model (models/nao/), installed as drake_cpg.models."""
