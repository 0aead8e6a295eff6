# tests of fitting/ (one file per unit)
