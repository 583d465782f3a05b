#pragma once
// A synthetic fetal 3-D ultrasound volume with a known answer, for tests, benchmarks and the bundled sample.
//
// The scene, in millimetres, in a 150 mm cube (x: towards the fetus's left; y: depth, the beam runs along +y
// from a probe above y = 0; z: towards the fetal head). Voxel centres sit at (i + 0.5) * spacing, so the
// volume's origin is spacing / 2 and physical coordinates equal scene coordinates.
//  - Near the probe, a curved band of maternal tissue (abdominal and uterine wall in layers), whose lower
//    surface is the top of the amniotic cavity.
//  - Dark amniotic fluid filling the cavity.
//  - The fetus facing the probe: a head (skull shell, darker brain, two fluid-filled lateral ventricles) with
//    ears and a face in profile: forehead, two eye sockets (depressions), nose, upper and lower lip with the
//    mouth between them, chin; a neck; a trunk with a bright spine and a fluid-filled stomach, which leaves
//    the volume through the z = 0 face. The left arm bends at the elbow and brings the hand up beside the
//    face, palm towards the probe, with four separate fingers and a thumb when the voxels are fine enough
//    (spacing <= 1.25 mm, i.e. size >= 120), else a mitten; the right arm lies along the trunk.
//  - A placenta on the far (posterior) wall behind the head: intensities overlap the fetus's, but at least
//    ~10 mm of fluid lies between them (as between the fetus and the wall), so threshold plus largest
//    6-connected component isolates the fetus, which is the largest bright piece.
//  - Floating debris: small bright blobs in the fluid, clear of everything else.
//  - Spatially correlated speckle (smoothed multiplicative noise, longer laterally than along the beam), a
//    slight blur of all edges, and an acoustic shadow behind the arm and hand (darker along +y).
// The anatomy and its placement are the same for every seed; the seed drives the speckle and the debris.
#include <cstdint>
#include <vector>

#include "core/progress.h"
#include "core/volume.h"

namespace fp {

struct PhantomOptions {
    int64_t size = 128;  ///< voxels along each axis; the spacing is 150 mm / size
    uint64_t seed = 1;   ///< speckle and debris
};

/// What each voxel of the phantom was drawn as (before noise).
enum class PhantomTissue : uint8_t {
    Fluid = 0,      ///< amniotic fluid, connected to the border
    Fetus = 1,      ///< fetal tissue (head, face, neck, trunk)
    FetalLimb = 2,  ///< fetal arm and hand: fetal tissue that casts the acoustic shadow
    Cavity = 3,     ///< fluid enclosed by fetal tissue (stomach, ventricles): part of the filled fetus
    Maternal = 4,   ///< abdominal and uterine wall
    Placenta = 5,
    Debris = 6,     ///< bright blobs floating in the fluid
};

/// True for the tissues that make up the filled fetus (the truth mask).
inline bool isFetal(PhantomTissue tissue)
{
    return tissue == PhantomTissue::Fetus || tissue == PhantomTissue::FetalLimb || tissue == PhantomTissue::Cavity;
}

struct Phantom {
    Volume volume;                  ///< size³ uint8 voxels, x fastest, spacing 150 / size mm, identity direction
    std::vector<uint8_t> truth_mask;  ///< 0/1, same grid: the fetus as drawn, cavities filled, one 6-connected piece
    std::vector<uint8_t> tissue;      ///< PhantomTissue per voxel, same grid
    double truth_volume_mm3 = 0.0;    ///< truth voxel count × voxel volume
    uint8_t suggested_threshold = 0;  ///< voxels >= this are tissue: between the fluid and the (shadowed) fetus
};

/// Generates the phantom; the same options always give the same bytes.
/// Precondition: options.size >= 8. Throws CancelledError if progress is cancelled.
Phantom makeFetalPhantom(const PhantomOptions& options, const Progress& progress = {});

}  // namespace fp
