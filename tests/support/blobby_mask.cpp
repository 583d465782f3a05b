#include "support/blobby_mask.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fp::test {
namespace {

struct Ball {
    double x, y, z, r;
};

class Random {
public:
    explicit Random(uint64_t seed) : m_state(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
    double uniform(double lo, double hi)
    {
        m_state ^= m_state << 13;
        m_state ^= m_state >> 7;
        m_state ^= m_state << 17;
        return lo + (hi - lo) * static_cast<double>(m_state >> 11) * (1.0 / 9007199254740992.0);
    }

private:
    uint64_t m_state;
};

}  // namespace

BinaryMask blobbyMask(int64_t n, uint64_t seed)
{
    Random random(seed);
    const double s = static_cast<double>(n);
    std::vector<Ball> balls;
    // The body: a chain of big balls along a wandering path, with bumps on it.
    double x = 0.3 * s, y = 0.5 * s, z = 0.5 * s;
    for (int i = 0; i < 12; ++i) {
        balls.push_back({x, y, z, random.uniform(0.10, 0.16) * s});
        x = std::clamp(x + random.uniform(0.0, 0.06) * s, 0.2 * s, 0.8 * s);
        y = std::clamp(y + random.uniform(-0.06, 0.06) * s, 0.25 * s, 0.75 * s);
        z = std::clamp(z + random.uniform(-0.06, 0.06) * s, 0.25 * s, 0.75 * s);
        for (int b = 0; b < 4; ++b)
            balls.push_back({x + random.uniform(-0.15, 0.15) * s, y + random.uniform(-0.15, 0.15) * s,
                             z + random.uniform(-0.15, 0.15) * s, random.uniform(0.02, 0.05) * s});
    }
    // Loose satellites, some touching the border.
    for (int i = 0; i < 20; ++i)
        balls.push_back({random.uniform(0.0, 1.0) * s, random.uniform(0.0, 1.0) * s, random.uniform(0.0, 1.0) * s,
                         random.uniform(0.01, 0.04) * s});
    // A tunnel through the body, carved afterwards.
    const Ball tunnel_axis{0.5 * s, 0.5 * s, 0.0, 0.05 * s};

    BinaryMask mask({n, n, n});
    auto range = [n](double c, double r, int64_t& lo, int64_t& hi) {
        lo = std::max<int64_t>(0, static_cast<int64_t>(std::floor(c - r)));
        hi = std::min<int64_t>(n - 1, static_cast<int64_t>(std::ceil(c + r)));
    };
    for (const Ball& b : balls) {
        int64_t x0, x1, y0, y1, z0, z1;
        range(b.x, b.r, x0, x1);
        range(b.y, b.r, y0, y1);
        range(b.z, b.r, z0, z1);
        for (int64_t k = z0; k <= z1; ++k)
            for (int64_t j = y0; j <= y1; ++j)
                for (int64_t i = x0; i <= x1; ++i) {
                    const double dx = static_cast<double>(i) - b.x, dy = static_cast<double>(j) - b.y,
                                 dz = static_cast<double>(k) - b.z;
                    if (dx * dx + dy * dy + dz * dz <= b.r * b.r) mask.set(i, j, k, 1);
                }
    }
    for (int64_t k = 0; k < n; ++k)
        for (int64_t j = 0; j < n; ++j)
            for (int64_t i = 0; i < n; ++i) {
                const double tx = static_cast<double>(i) - tunnel_axis.x, ty = static_cast<double>(j) - tunnel_axis.y;
                if (tx * tx + ty * ty <= tunnel_axis.r * tunnel_axis.r) mask.set(i, j, k, 0);
            }
    return mask;
}

}  // namespace fp::test
