# tests for kinsynth_codegen: not yet built.
