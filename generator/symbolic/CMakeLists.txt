# kinsynth_symbolic: not yet built.
