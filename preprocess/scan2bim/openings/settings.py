"""Settings of the openings stages: section ``[openings]``.

Every threshold of projecting points to their host walls, tracing rays through
the wall planes, finding and classifying holes, measuring them and finding a
door's swing lives here.
"""
from dataclasses import dataclass

from ..errors import ConfigError
from ..settings import section, setting


@section("openings")
@dataclass(frozen=True)
class OpeningSettings:
    """Openings: wall faces, rays through walls, holes, doors and windows, sizes and swings."""

    threads: int = setting(2, "Walls (and stations, when tracing rays) handled at once, in threads; 1 handles "
                           "them one after the other. The results are the same.", low=1, high=64)
    # project_to_wall
    index_cell: float = setting(0.5, "Plan cell (m) of the index used to gather the points near each wall.",
                                low=0.1, high=10.0)
    slab_band: float = setting(0.02, "Points this near (m) the storey's floor or ceiling are the slabs, not the "
                               "walls: they are left out of the points gathered near each wall (rays still reach "
                               "them). 0 keeps them.", low=0.0, high=0.2)
    face_inside: float = setting(0.015, "Points this far (m) behind a wall face (into the wall) still count as "
                                 "the face; deeper ones are reveals, recessed door leaves or the hole.",
                                 low=0.002, high=0.1)
    face_outside: float = setting(0.03, "Points this far (m) in front of a wall face still count as the face "
                                  "(door frames stand proud of it).", low=0.005, high=0.2)
    reveal_margin: float = setting(0.02, "Points deeper than this (m) behind both faces are inside the wall's "
                                   "thickness: reveals, sills, lintels, closed door leaves.", low=0.0, high=0.1)
    swing_reach: float = setting(1.1, "How far (m) in front of a face a door leaf is looked for.",
                                 low=0.3, high=2.0)
    # fit_faces
    face_search: float = setting(0.12, "A wall's face is looked for this far (m) either side of where its width "
                                 "puts it.", low=0.0, high=0.5)
    face_bin: float = setting(0.01, "Bin (m) of the histogram across a wall whose densest bin is its face; faces "
                              "nearer than this to their nominal place are left there.", low=0.002, high=0.05)
    face_contrast: float = setting(5.0, "A face is a histogram bin this many times denser than the median bin "
                                   "near it.", low=1.0, high=100.0)
    face_cover: float = setting(0.5, "... and its points cover at least this share of the wall's length.",
                                low=0.0, high=1.0)
    face_turn: float = setting(2.0, "Largest angle (degrees) a wall's scanned faces may turn off its centre-line "
                               "and be followed (both faces alike, by face_bin or more over half its length). "
                               "Walls sharing a direction are drawn along it up to the walls stage's "
                               "direction_separation off their faces.",
                               low=0.0, high=10.0)
    face_turn_step: float = setting(0.25, "... its line runs through the medians of its points in steps of this "
                                    "(m) along the wall.", low=0.02, high=5.0)
    face_turn_points: int = setting(5000, "... through at most this many of the face's points (an even sample).",
                                    low=100, high=10**8)
    min_face_points: int = setting(200, "A side with fewer points near its face keeps its nominal face.",
                                   low=1, high=1000000)
    # trace_rays
    ray_points: int = setting(3000000, "At most this many points (an even sample) are traced back to their "
                              "sensor to find rays through wall planes.", low=1000, high=1000000000)
    beyond_margin: float = setting(0.05, "A ray passes through a wall when its point lies this far (m) beyond "
                                   "the far face.", low=0.0, high=1.0)
    entry_depth: float = setting(0.1, "A point this far (m) or more behind the face its sensor sees, inside the "
                                 "wall's thickness, was reached through an opening in that face.", low=0.03,
                                 high=1.0)
    shadow_gap: float = setting(0.05, "A point this far (m) or more in front of the face its sensor sees casts "
                                "a shadow on the wall (furniture, a door leaf, however far from the wall): the "
                                "wall behind is hidden there. Points on walls cast none.", low=0.0, high=1.0)
    shadow_reach: float = setting(30.0, "... and less than this far (m) in front of it (1.2 was the old limit: "
                                  "only furniture against the wall).", low=0.1, high=1000.0)
    sensor_height: float = setting(1.5, "Sensor height (m) above the floor assumed when a station's sensor "
                                   "position is unknown and its height cannot be fitted to its ceiling points.",
                                   low=0.2, high=3.0)
    sensor_cell: float = setting(0.1, "Plan cell (m) of the density peak that locates an unknown sensor "
                                 "(the rays converge above it).", low=0.02, high=1.0)
    sensor_recentre: int = setting(3, "Times the disk of points around that peak (two cells across) is "
                                   "centred again on their median: the cell's centre need not be the sensor's. "
                                   "0 keeps the first median.", low=0, high=20)
    # fit_sensor_height
    sensor_fit_inner: float = setting(0.25, "An unknown sensor's height is fitted to its ceiling points from "
                                      "this far (m) from it, in plan ...", low=0.05, high=5.0)
    sensor_fit_outer: float = setting(2.0, "... to this far (m), in the azimuth sectors where the ceiling was "
                                      "seen that far.", low=0.2, high=20.0)
    sensor_fit_margin: float = setting(0.3, "... and nothing stood in the way of the rays to the ceiling this "
                                       "far (m) beyond that.", low=0.0, high=10.0)
    sensor_fit_sectors: int = setting(180, "Azimuth sectors around a sensor whose ring of ceiling is clear or "
                                      "not.", low=8, high=3600)
    sensor_fit_band: float = setting(0.05, "Points this near (m) the storey's ceiling are the ceiling's.",
                                     low=0.005, high=0.5)
    sensor_fit_points: int = setting(200, "Fewer ceiling points in clear sectors fit no height: sensor_height "
                                     "is assumed.", low=10, high=10**8)
    sensor_fit_quantiles: int = setting(500, "... fitted through their radii at this many evenly spaced shares "
                                        "of them.", low=20, high=10**6)
    sensor_fit_step: float = setting(0.002, "Step (m) of the heights tried.", low=0.0005, high=0.1)
    sensor_fit_misfit: float = setting(0.01, "A fit whose elevations spread less evenly than this (the root "
                                       "mean square of their departure from a straight line against their "
                                       "rank, over their range) is refused: a scanner that does not step evenly "
                                       "in elevation. sensor_height is assumed.", low=0.0001, high=1.0)
    # find_holes
    cell: float = setting(0.04, "Cell size (m) of the wall-face rasters.", low=0.01, high=0.2)
    closing_cells: int = setting(1, "Gaps in a face's points up to twice this many cells are closed (sparse "
                                 "scanning is not a hole).", low=0, high=10)
    spacing_block: float = setting(0.32, "Side (m) of the blocks of a face whose point count gives the spacing of "
                                   "its points (a face scanned from far away has them farther apart).",
                                   low=0.05, high=2.0)
    max_closing: float = setting(0.16, "Gaps in a sparsely scanned face are closed up to twice this (m) at most "
                                 "(narrower than any opening).", low=0.0, high=0.5)
    min_through_rays: int = setting(12, "A hole is an opening when at least this many rays pass through it.",
                                    low=1, high=100000)
    min_through_share: float = setting(0.02, "... and rays pass through at least this share of its cells.",
                                       low=0.0, high=1.0)
    hole_reach: float = setting(1.0, "How far (m) a hole grows from the cells rays passed through into cells "
                                "where neither face shows the wall and no shadow falls.", low=0.0, high=5.0)
    edge_search: float = setting(0.25, "How far (m) beyond the cells rays passed through an opening's edges "
                                 "are looked for.", low=0.02, high=1.0)
    min_width: float = setting(0.4, "Narrowest opening (m).", low=0.05, high=5.0)
    min_height: float = setting(0.4, "Lowest opening (m).", low=0.05, high=5.0)
    max_width: float = setting(4.0, "Widest opening (m); wider holes are left out.", low=0.5, high=50.0)
    # classify_holes
    door_max_sill: float = setting(0.1, "An opening whose bottom is at most this (m) above the floor reaches "
                                   "the floor: a door (or a French window, also a door).", low=0.0, high=0.5)
    door_min_height: float = setting(1.8, "A door is at least this high (m).", low=1.0, high=3.0)
    door_min_width: float = setting(0.6, "A closed door is at least this wide (m).", low=0.3, high=2.0)
    door_max_width: float = setting(1.6, "A door leaf is at most this wide (m): a closed door, a door found from its "
                                    "open leaf; a wider doorway has no single leaf, so no swing.", low=0.5, high=4.0)
    min_recess_share: float = setting(0.5, "A closed door's hole is filled with a recessed leaf in at least "
                                      "this share of its cells.", low=0.0, high=1.0)
    max_recess: float = setting(0.08, "A closed door leaf is recessed at most this (m) behind the face that "
                                "sees it.", low=0.01, high=0.5)
    min_recess: float = setting(0.01, "A closed door leaf is recessed at least this (m) behind the face that "
                                "sees it (shallower points are the face).", low=0.002, high=0.1)
    recess_bound: float = setting(0.1, "Width (m) of the bands beyond a closed door's jambs and above its head "
                                  "that must show the wall's face (or the door's casing).", low=0.02, high=0.5)
    min_bound_share: float = setting(0.5, "... in at least this share of their cells that were seen.",
                                     low=0.0, high=1.0)
    jamb_search: float = setting(0.2, "A closed door's edge is where the face (or casing) resumes within this "
                                 "(m) of its leaf's last points (a jamb seen at a slant hides the leaf's edge).",
                                 low=0.0, high=0.5)
    min_recess_spread: float = setting(0.012, "The recessed leaf's depth varies at most this (m, "
                                       "inter-quartile range): it is a plane.", low=0.001, high=0.1)
    junction_clearance: float = setting(0.05, "Openings keep this far (m) from the faces of walls meeting "
                                        "their host, and from its ends.", low=0.0, high=1.0)
    junction_angle: float = setting(15.0, "A wall meeting the host at less than this angle (degrees) is a "
                                    "duplicate piece of it (a wall stage artefact), not a junction that blocks "
                                    "openings.", low=0.0, high=45.0)
    # measure_openings
    edge_quantile: float = setting(0.01, "Share of a face's points allowed inside an opening's edge (stray "
                                   "points) when the edge is measured.", low=0.0, high=0.2)
    edge_row_quantile: float = setting(0.75, "An edge is this quantile of the rows' last points before the "
                                       "hole (rows hidden by furniture end farther out).", low=0.5, high=1.0)
    shadow_edge: float = setting(0.1, "An open door without a leaf beside it, whose face stops this far (m) or "
                                 "more outside its cells that rays crossed or nothing hid: a leaf standing where "
                                 "those cells begin is its hinge jamb (the face stopped at the leaf's shadow), as is "
                                 "the foot of a leaf whose face stops this far beyond it; a "
                                 "window's sill or head as far from them in a shadow is unseen (shadow_share); "
                                 "where the two faces' edges lie this far (and two cells) apart, the one nearer "
                                 "the opening is the edge.",
                                 low=0.02, high=1.0)
    shadow_share: float = setting(0.5, "A window's sill or head whose face stops at least shadow_edge short of the "
                                  "cells rays crossed, with this share of the cells between in a shadow without "
                                  "rays, is unseen: furniture ended the face.", low=0.05, high=1.0)
    min_edge_points: int = setting(8, "Fewest face points that measure an edge on one face.", low=1, high=1000)
    column_spread: float = setting(0.004, "A face scanned from afar shows its points in columns (rows, for a sill "
                                   "or head): points this close (m) along the wall belong to one. An edge's "
                                   "last column stands up to a column's spacing outside the true edge, so the "
                                   "edge is taken half the spacing in.", low=0.0005, high=0.05)
    column_gap_max: float = setting(0.08, "Columns farther apart than this (m) beside an edge are a gap in the "
                                    "face (a shadow, a casing's end), not its sampling: the edge stays at its "
                                    "last column (0 turns the half-spacing off).", low=0.0, high=0.5)
    reveal_spread: float = setting(0.02, "A reveal's points lie on one plane across the wall: their position "
                                   "along the wall (or height) varies at most this (m, inter-quartile range).",
                                   low=0.001, high=0.2)
    ray_quantile: float = setting(0.003, "An opening's edges cover the rays through it but this share of them "
                                  "on each side (stray rays).", low=0.0, high=0.2)
    min_reveal_points: int = setting(20, "Fewest reveal points that measure a wall's thickness.",
                                     low=3, high=100000)
    far_reveal_depth: float = setting(0.3, "Share of the wall's thickness a reveal must span to measure a jamb no "
                                      "ray through the opening came near (farther out, up to where the faces "
                                      "resume).", low=0.0, high=1.0)
    # door_swing
    min_leaf_points: int = setting(30, "Fewest points that show an open door leaf beside its opening.",
                                   low=1, high=100000)
    leaf_angle: float = setting(20.0, "An open leaf that hides its doorway stands within this angle (degrees) "
                                "of square to its wall.", low=1.0, high=60.0)
    leaf_spread: float = setting(0.03, "... and its points spread at most this (m, standard deviation) across "
                                 "its plane: a thin leaf, not furniture.", low=0.005, high=0.2)
    leaf_thickness: float = setting(0.04, "Thickness (m) of a door leaf: seen from the wall's side, an open leaf's "
                                    "face stands this far from its jamb.", low=0.0, high=0.1)
    leaf_head_gap: float = setting(0.03, "An open leaf's top this far (m) or more below where the wall's face resumes "
                                   "above it: that is the leaf's shadow edge, so the door's head is taken at the "
                                   "leaf's top and listed unseen.", low=0.005, high=0.5)
    leaf_eps: float = setting(0.05, "Plan cell (m) in which the points in front of a face are grouped into "
                              "leaves (connected cells).", low=0.01, high=0.5)
    leaf_cell_points: int = setting(3, "Fewest points in a plan cell that belong to a leaf (fewer are noise).",
                                    low=1, high=1000)
    leaf_door_slack: float = setting(0.1, "An opening found from rays that is at most this much (m) narrower than "
                                     "the doorway behind a leaf is kept; a narrower one (the leaf hid part of "
                                     "it) gives way to the doorway.", low=0.0, high=1.0)
    door_suspect_sill: float = setting(0.3, "A door-high opening whose foot no ray reached below this (m) is a "
                                       "door whose foot was hidden: with no wall's face under it, it stands on "
                                       "the floor; with one, it is left out, not reported as a window.",
                                       low=0.0, high=1.0)
    # fragments
    max_fragment_gap: float = setting(2.5, "Two collinear walls whose ends are at most this far apart (m) "
                                      "with rays through the gap are one fragmented wall.", low=0.1, high=10.0)
    collinear_offset: float = setting(0.05, "Largest offset (m) between the centre-lines of collinear walls.",
                                      low=0.0, high=0.5)
    collinear_angle: float = setting(2.0, "Largest angle (degrees) between collinear walls.", low=0.0, high=20.0)
    seed_gap: float = setting(0.1, "Cells rays passed through that are this close (m) belong to one opening.",
                              low=0.0, high=1.0)
    leaf_box: float = setting(0.12, "Half-width (m) along the wall of the box beside a door's edge where its "
                              "open leaf is looked for.", low=0.02, high=0.5)
    leaf_low: float = setting(0.2, "Bottom (m above the floor) of the box where a door leaf is looked for.",
                              low=0.0, high=1.5)
    leaf_high: float = setting(1.8, "Top (m above the floor) of the box where a door leaf is looked for.",
                               low=0.5, high=3.0)
    leaf_gap: float = setting(0.08, "A door leaf's points are looked for from this far (m) in front of the "
                              "face (frames and casings are nearer).", low=0.0, high=0.5)
    leaf_reach: float = setting(0.8, "... up to this share of the door's width in front of the face.",
                                low=0.1, high=1.0)
    leaf_span: float = setting(0.2, "An open leaf whose points span this far (m) or more out from the face shows "
                               "its line, and where it stands on the face: its hinge jamb, where its shadow hid "
                               "the face beside it.", low=0.02, high=2.0)
    # find_hidden_faces
    hidden_min_width: float = setting(0.6, "A patch of wall face no station saw (a shadow without rays) at least this "
                                      "wide (m) and hidden_min_height high may hide a window or door: run warns "
                                      "of it.", low=0.1, high=10.0)
    hidden_min_height: float = setting(1.0, "... and at least this high (m): taller than a sideboard's shadow.",
                                       low=0.1, high=10.0)
    # adapt_openings
    adapt_to_spacing: bool = setting(True, "Scale the cells, bands and point counts above for a scan sparser than "
                                     "reference_spacing between points (the spacing the wall stage measures).")
    reference_spacing: float = setting(0.015, "Spacing (m) between neighbouring points the defaults suit.",
                                       low=0.001, high=1.0)
    max_adapt_scale: float = setting(4.0, "Largest factor by which the settings are scaled for a sparse scan.",
                                     low=1.0, high=20.0)
    min_width_cells: int = setting(4, "A sparse scan's face cells grow with its spacing, but the narrowest "
                                   "opening (min_width) still spans at least this many (gaps of two cells are "
                                   "closed as sparse scanning).", low=3, high=100)
    sparse_edges_scale: float = setting(1.5, "A scan at least this many times sparser than reference_spacing has "
                                        "its openings' edges looked for around the cells rays passed through "
                                        "(edges_from \"rays\"); a scan nearer the reference keeps edges_from "
                                        "(its empty cells are open, as a dense scan's).", low=1.0, high=20.0)
    min_adapt_count: int = setting(3, "Point and ray counts scaled down for a sparse scan keep at least this "
                                   "many (fewer measure nothing).", low=1, high=100)
    min_niche: float = setting(0.4, "A patch of points inside a wall's thickness, above the floor and without "
                               "rays through it, at least this wide and high (m) is a niche or a recessed "
                               "panel: wall, not a hole an opening may grow into. 0 turns this off.",
                               low=0.0, high=5.0)
    edges_from: str = setting("hole", "Where an opening's edges are looked for (within edge_search) and kept "
                              "when no face measures them: around its \"hole\" (dense scans: an empty cell is "
                              "open) or around the cells \"rays\" passed through (sparse scans, where an empty "
                              "cell may just be unscanned and a hole runs on beyond its opening).",
                              choices=("hole", "rays"))

    def __post_init__(self):
        if self.sensor_fit_inner >= self.sensor_fit_outer:
            raise ConfigError("openings.sensor_fit_inner (%g m) must be less than openings.sensor_fit_outer (%g m): "
                              "the ring of ceiling a sensor's height is fitted to would be empty; set it smaller in "
                              "[openings]" % (self.sensor_fit_inner, self.sensor_fit_outer))
