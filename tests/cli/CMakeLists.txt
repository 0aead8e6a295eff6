# tests of cli/ (one file per unit)
