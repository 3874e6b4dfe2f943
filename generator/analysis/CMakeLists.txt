# kinsynth_analysis: not yet built.
