# tests for kinsynth_synthesis: not yet built.
