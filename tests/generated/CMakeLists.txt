# generated tests: not yet built.
