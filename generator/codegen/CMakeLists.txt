# kinsynth_codegen: not yet built.
