# The boundary sets of an Exodus II file as VTK and meshio see them, printed as JSON: side set 1
# read back by vtkExodusIIReader (which rebuilds each face from element + side number) against
# the external surface vtkDataSetSurfaceFilter finds on the element block, and node set 1 (meshio).
import sys, json, vtk, meshio
exo, = sys.argv[1:]
r = vtk.vtkExodusIIReader(); r.SetFileName(exo); r.UpdateInformation()
r.SetObjectStatus(vtk.vtkExodusIIReader.SIDE_SET, 0, 1)
r.Update()
blocks = {}
it = r.GetOutput().NewIterator(); it.InitTraversal()
while not it.IsDoneWithTraversal():
    blocks[it.GetCurrentMetaData().Get(vtk.vtkCompositeDataSet.NAME())] = it.GetCurrentDataObject(); it.GoToNextItem()
hexes = [b for n, b in blocks.items() if 'boundary' not in n][0]
sides = [b for n, b in blocks.items() if 'boundary' in n][0]
surface = vtk.vtkDataSetSurfaceFilter(); surface.SetInputData(hexes); surface.Update()
s = surface.GetOutput()
def quads(grid):
    out = set()
    for c in range(grid.GetNumberOfCells()):
        cell = grid.GetCell(c)
        out.add(tuple(sorted(tuple(round(x, 9) for x in grid.GetPoint(cell.GetPointId(k))) for k in range(cell.GetNumberOfPoints()))))
    return out
m = meshio.read(exo)
print(json.dumps({'side_set_faces': sides.GetNumberOfCells(), 'surface_quads': s.GetNumberOfCells(),
                  'same_faces': quads(sides) == quads(s), 'node_set': len(list(m.point_sets.values())[0]),
                  'surface_nodes': s.GetNumberOfPoints(), 'side_set_names': r.GetObjectName(vtk.vtkExodusIIReader.SIDE_SET, 0)}))
