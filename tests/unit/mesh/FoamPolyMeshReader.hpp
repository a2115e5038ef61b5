#pragma once
// A small reader for OpenFOAM ascii polyMesh files (constant/polyMesh/points, faces,
// boundary), enough to hand one wall patch to the DEM core in the tests.
//
// Supported: the ascii list format "N ( (x y z) ... )" for points and
// "N ( n(a b ...) ... )" for faces, the boundary dictionary list
// "N ( name { ... nFaces N; startFace N; ... } ... )", C and C++ comments and the
// FoamFile header. Binary files and compact face lists are rejected with an error.

#include "pneuBendDEM/Types.hpp"

#include <string>
#include <vector>

namespace pneuBendTest {

struct FoamPatch {
    std::string name;
    std::string type;
    long startFace = 0;
    long nFaces = 0;
};

/// One patch as a surface: its faces indexed into its own compact point list.
struct FoamPatchSurface {
    std::vector<pneuBend::dem::Vec3> points;
    std::vector<std::vector<int>> faces;
};

/// Each reader throws std::runtime_error (file name and reason) on a malformed file.
std::vector<pneuBend::dem::Vec3> readFoamPoints(const std::string& fileName);
std::vector<std::vector<int>> readFoamFaces(const std::string& fileName);
std::vector<FoamPatch> readFoamBoundary(const std::string& fileName);

/// The faces of patch `patchName` of the polyMesh in `polyMeshDir` (e.g.
/// "case/constant/polyMesh") with only the points they use. Face orientation is kept
/// (OpenFOAM: normals point out of the domain).
FoamPatchSurface readFoamPatch(const std::string& polyMeshDir, const std::string& patchName);

} // namespace pneuBendTest
