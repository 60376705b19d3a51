"""HLDU — the High Level Decision Unit (model of the cerebrum): where to walk, and where the
robot is relative to that path."""
