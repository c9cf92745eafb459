"""Settings of the wall stages: section ``[walls]``.

Every threshold of clean-up, face finding, furniture rejection, face pairing,
regularisation and measurement lives here, so that a ``--config`` file can tune
them and the manifest records them.
"""
from dataclasses import dataclass

from ..settings import section, setting


@section("walls")
@dataclass(frozen=True)
class WallSettings:
    """Walls: storey clean-up, vertical faces, furniture, pairing, junctions and measurement."""

    # adapt_settings
    adapt_to_spacing: bool = setting(True, "Scale the cells, bands and gaps below for a scan sparser than "
                                     "reference_spacing between points.")
    reference_spacing: float = setting(0.015, "Spacing (m) between neighbouring points the defaults suit.",
                                       low=0.001, high=1.0)
    spacing_share: float = setting(0.5, "The spacing is measured on the points of this middle share of the "
                                   "storey's height (walls more than floor and furniture).", low=0.05, high=1.0)
    max_adapt_scale: float = setting(4.0, "Largest factor by which the settings are scaled for a sparse scan.",
                                     low=1.0, high=20.0)
    max_adapt_separation: float = setting(20.0, "Largest direction_separation (degrees) a sparse scan is given "
                                          "(its noisy normals would split one wall into near-duplicate "
                                          "directions).", low=0.2, high=45.0)
    max_adapt_tolerance: float = setting(20.0, "Largest direction_tolerance (degrees) a sparse scan is given.",
                                         low=0.5, high=30.0)
    # clean_storey
    voxel_size: float = setting(0.02, "Plan size (m) of the voxels the storey is reduced to; faces are found "
                                "on this grid (the face offsets use the voxel centroids, so finer than it).",
                                low=0.005, high=0.2)
    z_bin: float = setting(0.1, "Height (m) of the voxels; a vertical face fills many of them in one column.",
                           low=0.01, high=0.5)
    slice_bottom: float = setting(0.05, "Points lower than this above the floor are left out of the wall "
                                  "slice (floor noise).", low=0.0, high=1.0)
    slice_top: float = setting(0.03, "Points closer than this to the ceiling are left out of the wall slice.",
                               low=0.0, high=1.0)
    surface_band: float = setting(0.08, "Half-thickness (m) of the bands around the floor and ceiling "
                                  "elevations whose points show free space (rays reached them).",
                                  low=0.01, high=0.5)
    footprint_cell: float = setting(0.1, "Cell size (m) of the plan rasters of ceiling and floor points.",
                                    low=0.02, high=1.0)
    free_cell: float = setting(0.05, "Cell size (m) of the plan raster of free space (floor and ceiling points "
                               "seen inside); finer than the thinnest wall's half.", low=0.01, high=0.5)
    footprint_closing: float = setting(0.5, "Gaps (m) in the ceiling points closed before the footprint "
                                       "is filled (lamps, shadows).", low=0.0, high=5.0)
    ray_bearing_step: float = setting(1.0, "Where the sensor positions are known, the footprint also takes the "
                                      "plan area swept by the rays to the ceiling, in wedges of this many "
                                      "degrees of bearing (a far ceiling seen as sparse rings).", low=0.1, high=30.0)
    ray_max_blank: float = setting(5.0, "... a wedge with no ray takes the shorter reach of its neighbours when "
                                   "the blank spans at most this many degrees.", low=0.0, high=45.0)
    ray_gap_share: float = setting(0.1, "... a wedge reaches out to its ceiling points until a gap longer than "
                                   "footprint_closing plus this share of the distance from the sensor (a wall, "
                                   "or a window to the outside).", low=0.0, high=1.0)
    footprint_stations: bool = setting(True, "Where the sensor positions are known, the footprint is the parts "
                                       "of the seen ceiling a sensor stood under: a room seen only through an "
                                       "opening is outside the scan (its walls would be guesses).")
    min_ceiling_area: float = setting(2.0, "Patches of seen ceiling smaller than this (m²) are not part of the "
                                      "building's footprint (specks seen outside).", low=0.0, high=1000.0)
    footprint_margin: float = setting(0.6, "The footprint is grown by this (m) before outside points are cut, "
                                      "so that the outer faces of exterior walls stay in.", low=0.0, high=5.0)
    min_voxel_points: int = setting(1, "Voxels holding fewer points than this are dropped as outliers.",
                                    low=1, high=1000)
    min_column_neighbours: int = setting(2, "A plan cell of the wall slice with fewer other occupied cells "
                                         "within isolation_radius than this is an isolated outlier and dropped.",
                                         low=0, high=1000)
    isolation_radius: float = setting(0.1, "Radius (m) of the neighbourhood of the outlier test (large enough "
                                      "for sparse scans).", low=0.01, high=2.0)
    # find_wall_planes
    min_column_bins: int = setting(3, "A plan cell counts as part of a vertical surface when it holds at "
                                   "least this many occupied voxels stacked in height.", low=1, high=100)
    normal_neighbours: int = setting(10, "Neighbours used to estimate each cell's plan normal (PCA).",
                                     low=4, high=200)
    normal_radius: float = setting(0.08, "Neighbours farther than this (m) are not used for the normal.",
                                   low=0.02, high=2.0)
    min_linearity: float = setting(0.8, "Cells whose neighbourhood is less elongated than this "
                                   "(1 - minor/major eigenvalue) are not on a flat face.", low=0.0, high=1.0)
    angle_bin: float = setting(0.5, "Bin (degrees) of the histogram of normal directions.", low=0.05, high=5.0)
    direction_separation: float = setting(1.8, "Two dominant directions are at least this many degrees apart; "
                                          "walls closer in angle than this are taken as parallel.",
                                          low=0.2, high=45.0)
    direction_tolerance: float = setting(8.0, "A cell belongs to a dominant direction when its normal is "
                                         "within this many degrees of it.", low=0.5, high=30.0)
    refine_length: float = setting(1.5, "Faces at least this long (m) correct their direction's angle by a line "
                                   "fit through their cells (a sparse scan's normals are off by degrees).",
                                   low=0.1, high=50.0)
    refine_rounds: int = setting(3, "Rounds of that line fit, each taking the cells near the line of the round "
                                 "before.", low=1, high=20)
    offset_bin: float = setting(0.005, "Bin (m) of the histogram of face offsets along a direction.",
                                low=0.001, high=0.1)
    face_band: float = setting(0.02, "Half-width (m) of a face: cells this close to a face line belong to it.",
                               low=0.003, high=0.2)
    face_tilt: float = setting(1.5, "Largest angle (degrees) a face's band turns off its direction to follow the "
                               "face's own line (a wall a degree off the walls it is taken as parallel to); a "
                               "face farther off keeps the direction's angle.", low=0.0, high=10.0)
    max_face_gap: float = setting(0.3, "A face is split where its cells leave a gap longer than this (m).",
                                  low=0.02, high=5.0)
    coverage_step: float = setting(0.1, "Step (m) along a face at which its coverage and its reach to the "
                                   "ceiling are counted.", low=0.01, high=1.0)
    min_face_length: float = setting(0.5, "Faces shorter than this (m) are dropped (columns, clutter).",
                                     low=0.05, high=10.0)
    max_door_gap: float = setting(1.3, "A face resumes past a door: a face piece shorter than min_face_length "
                                  "is kept as part of the face it continues when the gap between them is at "
                                  "most this long (m) and bridged by the wall (lintel or leaf columns).",
                                  low=0.0, high=5.0)
    # find_edge_faces
    edge_faces: str = setting("sparse", "A long straight stretch of the footprint's edge with no face on it but "
                              "wall columns along it is a face (a far wall seen as scattered scan lines): "
                              "\"sparse\" on scans sparser than reference_spacing, \"always\", or \"never\".",
                              choices=("sparse", "always", "never"))
    edge_min_length: float = setting(2.0, "Shortest stretch (m) of the footprint's edge taken as a face.",
                                     low=0.1, high=50.0)
    edge_search: float = setting(0.4, "Columns from half this distance (m) inside the edge outwards support it "
                                 "(a ragged edge spreads this far).", low=0.01, high=2.0)
    edge_reach: float = setting(1.0, "... up to this distance (m) beyond it: far from the station the ceiling "
                                "is seen too thinly to reach the wall, which stands beyond its seen end.",
                                low=0.01, high=5.0)
    edge_min_columns: float = setting(3.0, "Fewest supporting columns per metre of edge.", low=0.1, high=100.0)
    edge_quantile: float = setting(0.8, "The face lies at this quantile of those columns' depths outwards (the "
                                   "wall behind the furniture standing along it).", low=0.0, high=1.0)
    edge_outside: float = setting(1.5, "The outside must lie this far (m) beyond the edge (not the next room, "
                                  "seen through an opening) ...", low=0.1, high=20.0)
    edge_outside_share: float = setting(0.8, "... along at least this share of its length.", low=0.0, high=1.0)
    # drop_furniture
    top_band: float = setting(0.05, "A face reaches the ceiling where it has points within this (m) under the "
                              "top of the wall slice (furniture stops at least a hand's width short).",
                              low=0.01, high=2.0)
    top_search: float = setting(0.02, "A face reaches the ceiling where a column within this distance (m) of its "
                                "line does (the top of a wall that leans, or of a sparse scan's wall, falls in "
                                "the cells beside its body).", low=0.0, high=0.5)
    min_top_coverage: float = setting(0.5, "Share of a face's length that must reach the ceiling for it to "
                                      "be a full-height wall face.", low=0.0, high=1.0)
    min_face_height: float = setting(0.4, "A face spanning less than this (m) from its bottom to its top is a "
                                     "beam, a lamp or a table's edge, not a wall.", low=0.0, high=5.0)
    min_short_wall_height: float = setting(1.0, "A face that stops short of the ceiling is still a wall when "
                                           "it is at least this tall (m) and stands free.", low=0.1, high=5.0)
    furniture_depth: float = setting(1.0, "A face that stops short and stands within this (m) in front of a "
                                     "parallel full-height face is furniture.", low=0.0, high=5.0)
    furniture_overlap: float = setting(0.8, "A face reaching the ceiling within furniture_depth of a longer outer "
                                       "wall face, along this share of its length, is tall furniture (a bookcase, a "
                                       "cupboard), not an inside wall.", low=0.0, high=1.0)
    min_floor_share: float = setting(0.3, "... and the floor was seen on both sides of it along at least this "
                                     "share of its length.", low=0.0, high=1.0)
    # pair_faces or trace_regions
    route: str = setting("pairing", "How faces become walls: \"pairing\" pairs the two opposite faces of each "
                         "wall (pair_faces); \"regions\" is the paper's route (trace_regions): face lines extended "
                         "and intersected into regions, walls = building minus rooms, centre-lines and widths from "
                         "the wall strips. On the simulated presets both give the same walls to the millimetre but for "
                         "two interior widths (0.1 to 0.3 cm MAE worse by regions), and pairing is 20 times faster.",
                         choices=("pairing", "regions"))
    min_thickness: float = setting(0.04, "Thinnest wall (m): two opposite faces closer than this are not "
                                   "paired.", low=0.005, high=1.0)
    max_thickness: float = setting(0.6, "Thickest wall (m): two opposite faces farther apart are not paired.",
                                   low=0.05, high=3.0)
    min_pair_overlap: float = setting(0.2, "Two faces pair only where they run side by side for at least "
                                      "this long (m).", low=0.0, high=10.0)
    max_free_share: float = setting(0.3, "Two faces do not pair when more than this share of the strip "
                                    "between them shows free space (floor or ceiling points).", low=0.0, high=1.0)
    max_leaf_length: float = setting(1.3, "A face no longer than this (m) that stops short of the ceiling may be "
                                     "a closed door's leaf.", low=0.0, high=5.0)
    max_leaf_recess: float = setting(0.1, "... it is one when it stands at most this far (m) behind a longer "
                                     "coplanar full-height face of the same wall: it takes that face's plane.",
                                     low=0.0, high=0.5)
    free_probe: float = setting(0.2, "Distance (m) beyond a face at which free space (a room) is looked for.",
                                low=0.02, high=2.0)
    exterior_thickness: float = setting(0.30, "Thickness (m) given to an exterior wall whose outside face was "
                                        "not scanned (marked width_assumed).", low=0.02, high=2.0)
    interior_thickness: float = setting(0.12, "Thickness (m) given to an inside wall seen from one side only "
                                        "(marked width_assumed).", low=0.02, high=2.0)
    reveal_share: float = setting(0.0, "Where an exterior wall's outside face was not scanned, its thickness "
                                  "is the depth reached by this top share of the columns seen behind its "
                                  "inside face (window and door reveals).", low=0.0, high=0.5)
    reveal_gap: float = setting(0.08, "... the reveals end at the first break this deep (m) between the columns "
                                "behind the face (beyond it: things seen through the opening).", low=0.0, high=1.0)
    min_reveal_columns: int = setting(20, "Fewest columns behind an exterior wall's inside face needed to "
                                      "measure its thickness from the reveals.", low=1, high=10000)
    reveal_tail_columns: int = setting(1, "... the deepest reveal column counts only with at least this many "
                                       "others within reveal_tail_depth in front of it (a lone deeper one is "
                                       "noise, or something outside).", low=0, high=1000)
    reveal_tail_depth: float = setting(0.02, "... within this depth (m).", low=0.001, high=0.5)
    min_single_length: float = setting(1.0, "An inside wall seen from one side only must be at least this long "
                                       "(m); shorter lone faces are clutter.", low=0.0, high=20.0)
    # regularise_walls
    merge_offset: float = setting(0.04, "Collinear walls whose centre-lines are this close (m) are merged.",
                                  low=0.0, high=1.0)
    merge_width: float = setting(0.04, "... and whose thicknesses differ by at most this (m). Pieces of an "
                                 "exterior wall seen from one side whose reveal depths differ by more than this "
                                 "take the thickness of the one measured on more reveal columns.",
                                 low=0.0, high=1.0)
    merge_gap: float = setting(2.0, "... and whose ends are at most this far apart (m).", low=0.0, high=10.0)
    junction_snap: float = setting(0.45, "A wall end this close (m) to another wall's centre-line (beyond "
                                   "half that wall's thickness) is snapped onto it (L and T junctions).",
                                   low=0.0, high=5.0)
    min_junction_angle: float = setting(15.0, "Walls meeting at less than this angle (degrees) are not "
                                        "joined.", low=1.0, high=90.0)
    exterior_extension: float = setting(3.0, "Free ends of exterior walls are extended up to this far (m) to "
                                        "close the building's outline where a corner was not seen.",
                                        low=0.0, high=50.0)
    exterior_merge_gap: float = setting(8.0, "Collinear exterior pieces are merged across an unseen gap up to "
                                        "this long (m) when the room side of the gap is inside the building.",
                                        low=0.0, high=100.0)
    min_wall_length: float = setting(0.3, "Walls shorter than this (m) after regularising are dropped.",
                                     low=0.0, high=10.0)
    # measure_walls
    height_tolerance: float = setting(0.2, "A wall whose top is more than this (m) below the ceiling stops "
                                      "short: its height is its own top.", low=0.0, high=2.0)
    assumed_confidence: float = setting(0.7, "Factor on the confidence of a wall whose width is assumed.",
                                        low=0.0, high=1.0)
    min_walls: int = setting(2, "A storey with fewer walls than this is refused (no building found).",
                             low=1, high=100)
