"""Settings of the scan simulator (section ``[simulate]``)."""
from dataclasses import dataclass

from ..settings import section, setting


@section("simulate")
@dataclass(frozen=True)
class SimulateSettings:
    """Scan simulator: scanner, noise and scene-layout parameters."""

    resolution_factor: float = setting(
        1.0, "Multiplies each preset's angular step between rays; 2 gives about a quarter of the points "
        "(tests use coarse steps to run fast).", low=0.25, high=20.0)
    range_limit: float = setting(30.0, "Longest range the scanner measures, in metres.", low=1.0, high=300.0)
    min_range: float = setting(0.4, "Shortest range the scanner measures, in metres.", low=0.0, high=5.0)
    lowest_elevation: float = setting(
        -60.0, "Lowest ray elevation in degrees; below it the tripod blocks the view.", low=-90.0, high=0.0)
    noise_sigma_min: float = setting(0.002, "Smallest per-station range noise sigma, in metres.", low=0.0, high=0.1)
    noise_sigma_max: float = setting(0.005, "Largest per-station range noise sigma, in metres.", low=0.0, high=0.1)
    outlier_share: float = setting(
        0.0005, "Share of points that are outliers (mixed pixels: a random shorter range).", low=0.0, high=0.2)
    registration_error_min: float = setting(
        0.001, "Smallest per-station registration error (rigid shift and turn), in metres.", low=0.0, high=0.1)
    registration_error_max: float = setting(
        0.003, "Largest per-station registration error, in metres.", low=0.0, high=0.1)
    station_height_min: float = setting(1.2, "Lowest scanner height above the floor, in metres.", low=0.3, high=3.0)
    station_height_max: float = setting(1.8, "Highest scanner height above the floor, in metres.", low=0.3, high=3.0)
    station_area: float = setting(
        30.0, "Floor area (m²) one station covers; bigger rooms get more stations.", low=5.0, high=500.0)
    station_coverage: float = setting(
        0.95, "Share of a room's walls (furniture aside) its stations should see; a room seen less, such as an "
        "L-shaped one, gets up to two more stations.", low=0.0, high=1.0)
    station_spacing: float = setting(
        10.0, "Length (m) of a room one station covers; longer rooms and corridors get one more station for each "
        "such length, as a surveyor would place them.", low=2.0, high=100.0)
    junction_clearance: float = setting(
        0.2, "Free wall length (m) between an opening and the face of a wall meeting its host.", low=0.0, high=2.0)
    opening_gap: float = setting(0.3, "Least wall length (m) between two openings in one wall.", low=0.05, high=3.0)
    door_leaf_thickness: float = setting(0.04, "Thickness of a door leaf, in metres.", low=0.01, high=0.1)
    closed_door_recess: float = setting(
        0.03, "How far a closed door leaf sits back from the wall face, in metres.", low=0.0, high=0.2)
    frame_depth: float = setting(0.015, "How far a door frame stands proud of the wall face, in metres.", low=0.0, high=0.1)
    frame_width: float = setting(0.06, "Width of a door frame's casing on the wall face, in metres.", low=0.0, high=0.3)
    window_frame_width: float = setting(0.0, "Width (m) of a window frame's profile, seen from the room: a frame "
                                        "inside the opening, in the middle of the wall's thickness, around the "
                                        "glass (which returns nothing). 0: no frames.", low=0.0, high=0.3)
    window_frame_depth: float = setting(0.07, "... and its depth across the wall (m).", low=0.01, high=0.5)
    slab_thickness: float = setting(0.25, "Thickness of floor, ceiling and storey slabs, in metres.", low=0.05, high=1.0)
    outside_extent: float = setting(35.0, "How far the outside ground reaches beyond the building, in metres.",
                                    low=0.0, high=200.0)
