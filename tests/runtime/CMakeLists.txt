# runtime tests: not yet built.
