#pragma once
// A reduced-scale simulation against full-scale recordings: forces scale with the box area,
// vertical and horizontal paths with the box's height and length (config.h's ComparisonScale; a
// smoke test, not similarity). Either side can be carried onto the other's scale.
#include "ballast/config.h"
#include "ballast/recording.h"

namespace ballast::analysis {

// Forces (normal, shear, the normal load) x s.force, the vertical path x s.vertical, the shear path
// x s.horizontal; other channels unchanged.
Recording scaled(Recording r, const ComparisonScale& s);

// The scale that undoes s (full-scale recordings onto a reduced box).
ComparisonScale inverse(const ComparisonScale& s);

}  // namespace ballast::analysis
