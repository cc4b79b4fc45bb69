// Steinhardt bond-orientational order (Steinhardt, Nelson & Ronchetti, Phys. Rev. B 28,
// 784 (1983)) and the crystal-like particles of ten Wolde, Ruiz-Montero & Frenkel
// (J. Chem. Phys. 104, 9932 (1996)), to tell a dense random packing that crystallises
// from one that stays amorphous or collapses into clusters.
//
// Bonds join particles closer than cutoff (default 1.4 d, about the first minimum of
// g(r) in dense fluids). For each particle i, q6m(i) = mean over its bonds of Y6m(r_ij);
// two bonded particles are "connected" when the normalised q6(i).q6(j)* exceeds 0.7, and
// a particle is crystal-like with at least 7 connections. The global Q6 averages Y6m
// over all bonds: about 0.575 in a perfect FCC crystal, near 1/sqrt(bonds) in a fluid.
#pragma once

#include "enskog/core/system.hpp"

namespace enskog {

struct BondOrder {
  double q6_global = 0.0;         // Q6 of all bonds
  double crystal_fraction = 0.0;  // crystal-like particles / N
  double mean_bonds = 0.0;        // bonds per particle
};

struct BondOrderSettings {
  double cutoff_over_diameter = 1.4;
  double connection_threshold = 0.7;
  int connections_for_crystal = 7;
};

// Throws enskog::Error if the box is shorter than twice the cutoff (bonds would be
// ambiguous between periodic images).
BondOrder bond_order(const System& system, const BondOrderSettings& settings = {});

}  // namespace enskog
