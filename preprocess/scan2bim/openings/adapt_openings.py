"""Adapt the openings settings to a sparse scan, as the wall stage adapts its own.

The defaults suit a scan reduced to about ``reference_spacing`` between points.
A sparser scan (a few centimetres between points, as from a tilting line
scanner) leaves most of the 4 cm face cells empty, so every face would be
full of holes; its few rays through an opening fall short of counts meant for
a dense scan; and its faces are noisier, so a face's points spread deeper
than a dense scan's. The pipeline measures the spacing once, for the wall
stage (:func:`~scan2bim.walls.adapt_settings.point_spacing`), and passes it here.
"""
from dataclasses import replace

from ..walls.adapt_settings import spacing_factor
from .settings import OpeningSettings


def adapt_opening_settings(settings, spacing):
    """``settings`` scaled for a scan whose points lie ``spacing`` apart (unchanged when dense enough).

    With ``f = spacing / reference_spacing`` (at most ``max_adapt_scale``):

    * lengths that must hold a few points grow with ``f``: the face cells
      (``cell``; but the narrowest opening still spans ``min_width_cells`` of
      them, as gaps of two cells are closed), the blocks that measure a
      face's spacing, the largest gap closed in a face (``max_closing``) and
      the gap between rays of one opening (``seed_gap``);
    * depths grow with ``f``: a sparse face is noisier, so its points spread
      deeper in front of and behind it (``face_inside``, ``face_outside``),
      its fitted face moves further (``face_search``), and the margins that
      tell a ray through the wall (``beyond_margin``), a ray into its
      thickness (``entry_depth``) or a shadow (``shadow_gap``) from the
      face's own noise grow too; an opening's foot is known to a coarser cell,
      so ``door_max_sill`` grows too (never to ``door_suspect_sill``);
    * an empty cell of a sparse face may just be unscanned, so a hole runs on
      beyond its opening into cells furniture or a grazing view left empty: at
      ``f`` of ``sparse_edges_scale`` or more the edges are looked for around
      the cells rays passed through (``edges_from`` "rays"); they are known to
      a cell each, so an opening ``max_width`` wide may measure up to two cells
      wider;
    * counts of points on an area fall with ``f²`` (``min_face_points``,
      ``min_leaf_points``), counts along a line with ``f`` (``min_edge_points``,
      the rows of an edge). A reveal's count falls with ``f`` only: a handful
      of points lies on "one plane" by chance (``min_reveal_points``). The rays that must pass
      through a hole fall with ``f`` only, not ``f²``: a sparse scan's few stray
      rays through gaps between its face points must not make an opening
      (every count keeps at least ``min_adapt_count``).

    Examples
    --------
    >>> s = adapt_opening_settings(OpeningSettings(), 0.03)
    >>> round(s.cell, 3), round(s.face_inside, 3), s.min_through_rays, s.min_face_points, s.edges_from
    (0.08, 0.03, 6, 50, 'rays')
    >>> round(adapt_opening_settings(OpeningSettings(), 0.045).cell, 3)     # min_width / min_width_cells
    0.1
    >>> adapt_opening_settings(OpeningSettings(), 0.016).edges_from          # hardly sparser than the reference
    'hole'
    >>> adapt_opening_settings(OpeningSettings(), 0.01) == OpeningSettings()
    True
    >>> off = OpeningSettings(adapt_to_spacing=False)
    >>> adapt_opening_settings(off, 0.045) == off
    True
    """
    s = settings
    f = spacing_factor(s, spacing)
    if f is None:
        return s

    def area(count):
        return max(s.min_adapt_count, int(round(count / (f * f))))

    def line(count):
        return max(s.min_adapt_count, int(round(count / f)))

    cell = min(s.cell * f, s.min_width / s.min_width_cells)
    return replace(
        s, cell=cell, max_width=s.max_width + 2.0 * cell, spacing_block=s.spacing_block * f, max_closing=s.max_closing * f,
        seed_gap=s.seed_gap * f, face_inside=s.face_inside * f, face_outside=s.face_outside * f,
        face_search=s.face_search * f, beyond_margin=s.beyond_margin * f, shadow_gap=s.shadow_gap * f,
        entry_depth=s.entry_depth * f, door_max_sill=min(s.door_max_sill * f, s.door_suspect_sill),
        edges_from="rays" if f >= s.sparse_edges_scale else s.edges_from,
        min_face_points=area(s.min_face_points), min_reveal_points=line(s.min_reveal_points),
        min_leaf_points=area(s.min_leaf_points), min_edge_points=line(s.min_edge_points),
        min_through_rays=line(s.min_through_rays))
