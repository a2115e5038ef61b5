#pragma once
// WallFaceWear: what the particles did to one face of the wall surface, summed over the
// DEM steps since the last reset, for a wall wear map (where a bend erodes).
//
// Per particle-wall contact and step of length dt (the contact's relative velocity at
// the contact point split into its normal part v_n and tangential part v_t):
//   impacts         contact onsets on the face
//   impactEnergy    sum over onsets of 1/2 m v_n^2 [J], the normal kinetic energy the
//                   particle brings (erosion by impact, Finnie-type wear models)
//   normalWork      sum |F_n v_n| dt [J], the work of the normal force (load and unload)
//   tangentialWork  sum |F_t . v_t| dt [J], the work of the tangential (friction) force,
//                   the abrasion term of Archard-type wear models
// A contact belongs to the face of the facet that holds its deepest point.

#include <cstdint>

namespace pneuBend {
namespace dem {

struct WallFaceWear {
    std::uint64_t impacts = 0;
    double impactEnergy = 0.0;    ///< [J]
    double normalWork = 0.0;      ///< [J]
    double tangentialWork = 0.0;  ///< [J]
};

} // namespace dem
} // namespace pneuBend
