// `enskog reproduce cohesion`: y3 and the structure of cohesive soft spheres over seven
// decades of w (the paper's 6e-8 to beyond agglomeration), against the closure from
// contacts (theory/cohesive_virial.hpp); the map of the homogeneous state; the fitted
// closure in closure.json, ready for `enskog export closure`. One resumable sweep
// (OUT/runs/), figures (OUT/figNN.png, .svg, OUT/data/), report.md and report.html.
#pragma once

#include "enskog/reproduce/study_run.hpp"

namespace enskog::reproduce {

ReproduceResult reproduce_cohesion(const ReproduceOptions& options);

}  // namespace enskog::reproduce
