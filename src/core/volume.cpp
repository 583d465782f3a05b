#include "core/volume.h"

namespace fp {

std::array<double, 3> Volume::toPhysical(double i, double j, double k) const
{
    const double a = i * spacing[0];
    const double b = j * spacing[1];
    const double c = k * spacing[2];
    const auto& d = direction;
    return {origin[0] + d[0] * a + d[1] * b + d[2] * c,
            origin[1] + d[3] * a + d[4] * b + d[5] * c,
            origin[2] + d[6] * a + d[7] * b + d[8] * c};
}

bool Volume::mirrored() const
{
    const auto& d = direction;
    const double det = d[0] * (d[4] * d[8] - d[5] * d[7]) - d[1] * (d[3] * d[8] - d[5] * d[6]) +
                       d[2] * (d[3] * d[7] - d[4] * d[6]);
    const double spacing_sign = spacing[0] * spacing[1] * spacing[2];
    return det * spacing_sign < 0.0;
}

}  // namespace fp
