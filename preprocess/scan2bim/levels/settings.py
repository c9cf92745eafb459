"""Settings of the level detection: section ``[levels]``."""
from dataclasses import dataclass

from ..settings import section, setting


@section("levels")
@dataclass(frozen=True)
class LevelSettings:
    """Finding storeys from the horizontal surfaces: floors, ceilings and their pairing."""

    voxel: float = setting(0.05, "Voxel size (m) of the downsampled cloud on which normals are estimated.",
                           low=0.005, high=0.5)
    max_points: int = setting(150_000, "At most this many downsampled points (a seeded random sample) get "
                              "normals and are used to find the surfaces; the plan cells grow with the "
                              "sampling so that their expected counts stay the same; the elevations "
                              "are refined on the full cloud.", low=1000, high=50_000_000)
    presample: int = setting(10, "Before the voxel downsampling, a cloud of more than this many times "
                             "max_points is cut to that many points by a seeded random sample (a dense surface "
                             "still fills its voxels; the downsampling of every point is the slow part).",
                             low=1, high=1000)
    refine_points: int = setting(300_000, "A surface's elevation is refined on at most this many of the points "
                                 "in its band (a seeded random sample).", low=1000, high=100_000_000)
    neighbours: int = setting(16, "Neighbours used to estimate a normal.", low=5, high=100)
    max_tilt: float = setting(10.0, "A point is on a horizontal surface when its normal is within this many "
                              "degrees of vertical.", low=1.0, high=45.0)
    level_scan: bool = setting(True, "Level a tilted scan first: turn the cloud so that its horizontal "
                               "surfaces are horizontal (the rotation is recorded in the manifest).")
    level_points: int = setting(30_000, "The tilt is measured on at most this many downsampled points.",
                                low=1000, high=10_000_000)
    level_cone: float = setting(3.0, "The up direction is refined on the normals within this many degrees of "
                                "the first estimate (the median normal within max_tilt of vertical).",
                                low=0.2, high=20.0)
    min_level_tilt: float = setting(0.2, "A scan tilted less than this (degrees) is taken as level and left "
                                    "untouched.", low=0.0, high=10.0)
    max_level_tilt: float = setting(8.0, "A scan tilted more than this (degrees) is not levelled (it is not a "
                                    "tilted scan but a wrongly oriented one: see --up).", low=0.5, high=45.0)
    bin: float = setting(0.01, "Bin width (m) of the elevation histogram of horizontal points.",
                         low=0.001, high=0.1)
    min_separation: float = setting(0.12, "Two horizontal surfaces closer than this (m) in elevation are one.",
                                    low=0.02, high=1.0)
    band: float = setting(0.04, "Half-thickness (m) of a horizontal surface around its elevation.",
                          low=0.005, high=0.3)
    cell: float = setting(0.25, "Cell size (m) of the plan grid that measures a surface's area.",
                          low=0.05, high=2.0)
    min_cell_points: int = setting(3, "A plan cell belongs to a surface when it holds at least this many "
                                   "downsampled points of it; sparse outside ground seen through windows "
                                   "does not.", low=1, high=1000)
    min_area: float = setting(4.0, "Smallest floor or ceiling area (m²); table tops are smaller.",
                              low=0.1, high=10_000.0)
    min_area_share: float = setting(0.15, "Smallest floor or ceiling area as a share of the largest horizontal "
                                    "surface.", low=0.0, high=1.0)
    side_gap: float = setting(0.03, "Gap (m) between a surface and the layers above and below it in which "
                              "the other points are counted.", low=0.0, high=0.5)
    side_depth: float = setting(0.15, "Depth (m) of those layers: a floor has points just above it and none "
                                "just below (the slab), a ceiling the reverse.", low=0.02, high=1.0)
    side_margin: float = setting(0.2, "A surface is a floor when (above - below) / (above + below) exceeds "
                                 "this, a ceiling when it is below minus this.", low=0.0, high=1.0)
    min_clear: float = setting(1.8, "Smallest clear height (m) of a storey, floor to ceiling.",
                               low=0.5, high=20.0)
    max_clear: float = setting(8.0, "Largest clear height (m) of a storey.", low=1.0, high=100.0)
    min_overlap: float = setting(0.3, "A ceiling must cover at least this share of its floor's plan cells "
                                 "(or the floor of the ceiling's).", low=0.0, high=1.0)
    max_below_share: float = setting(0.05, "A surface whose side test is ambiguous (a floor hidden under "
                                     "furniture) is still a floor of a ceiling when at most this share of the "
                                     "points in the ceiling's plan cells, between the storey below and the "
                                     "ceiling, lies below it.", low=0.0, high=1.0)
    station_low: float = setting(1.0, "Or when a known scanner station in the ceiling's plan cells stands at "
                                 "least this high (m) above it ...", low=0.0, high=5.0)
    station_high: float = setting(2.0, "... and at most this high (m): stations stand 1.2-1.8 m above the "
                                  "floor.", low=0.1, high=10.0)
