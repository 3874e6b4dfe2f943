# kinsynth_synthesis: not yet built.
