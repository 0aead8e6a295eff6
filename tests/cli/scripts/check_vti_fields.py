# Opens a fields .vti with the VTK library's own reader (Debian's python3-vtk9) and prints what
# the test compares with the CSV beside it: the grid, the arrays, and sums of two of them.
import sys

import vtk

reader = vtk.vtkXMLImageDataReader()
reader.SetFileName(sys.argv[1])
reader.Update()
data = reader.GetOutput()
points = data.GetPointData()
print("dims", *data.GetDimensions())
print("origin", *data.GetOrigin())
print("spacing", *data.GetSpacing())
print("arrays", *[points.GetArrayName(i) for i in range(points.GetNumberOfArrays())])
for name in ("rho", "bottom_fz"):
    a = points.GetArray(name)
    print("sum", name, repr(sum(a.GetValue(i) for i in range(a.GetNumberOfTuples()))))
print("time", repr(data.GetFieldData().GetArray("TimeValue").GetValue(0)))
