# tests for kinsynth_analysis: not yet built.
