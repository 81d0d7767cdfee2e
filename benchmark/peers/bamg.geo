// Gmsh options shared by the peer scripts: BAMG (anisotropic, 2D) driven by Field[1] alone,
// written as MSH 2.2 for measure_mesh.
Background Field = 1;
Mesh.Algorithm = 7;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.MshFileVersion = 2.2;
