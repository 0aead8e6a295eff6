# tests of dem/ (one file per unit)
