#pragma once
#include <span>

#include "ballast/dem/geometry/clump_template.h"

namespace ballast::dem {

// Throws TemplateError unless every radius is positive, no two spheres overlap by more than the
// tolerance (decided in exact rational arithmetic) and the spheres form one connected body.
void check_template(std::span<const Sphere> spheres, const TemplateChecks& checks);

}  // namespace ballast::dem
