# package tests: not yet built.
