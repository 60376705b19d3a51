"""CPG layer: Learner-CPG neural networks of adaptive oscillatory neurons."""
