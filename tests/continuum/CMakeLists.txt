# tests of continuum/ (one file per unit)
