# tests for kinsynth_symbolic: not yet built.
