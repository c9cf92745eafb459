"""Format an :class:`~scan2bim.evaluate.evaluate_handoff.Evaluation` as a text table."""
import math


def _n(value, digits=3, unit=""):
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return ("%.*f" % (digits, value)) + unit


def _pct(value):
    return "-" if math.isnan(value) else "%.1f %%" % (100.0 * value)


def _signed(value):
    """``value`` (m) with its sign, to the millimetre: ``+0.000 m``, never ``-0.000 m``, for what rounds to zero."""
    shown = round(value, 3)
    return "%+.3f m" % (shown if shown != 0.0 else 0.0)


def _row(label, value):
    return "  %-34s %s" % (label, value)


def format_evaluation(evaluation):
    """The figures of ``evaluation`` as a readable, fixed-width table.

    Errors with nothing to average show as ``-``.

    >>> from scan2bim.handoff import Handoff, Level, Manifest
    >>> from scan2bim.evaluate import evaluate_handoffs
    >>> empty = Handoff(Manifest(levels=(Level("Level 0", 0.0, 2.7),)))
    >>> print(format_evaluation(evaluate_handoffs(empty, empty)).splitlines()[0])
    Walls (ISPRS indoor benchmark): 0 true, 0 predicted, 0 true and 0 predicted matched
    """
    e = evaluation
    w = e.walls
    lines = [
        "Walls (ISPRS indoor benchmark): %d true, %d predicted, %d true and %d predicted matched" % (
            w.truth_walls, w.result_walls, w.matched_truth_walls, w.matched_result_walls),
        _row("completeness", _n(w.completeness)),
        _row("correctness", _n(w.correctness)),
        _row("centre-line offset", _n(w.offset, unit=" m")),
        _row("thickness MAE interior / exterior", "%s / %s" % (
            _n(w.thickness_mae_interior, unit=" m"), _n(w.thickness_mae_exterior, unit=" m"))),
        _row("thickness MRE interior / exterior", "%s / %s" % (
            _pct(w.thickness_mre_interior), _pct(w.thickness_mre_exterior))),
        _row("height MAE", _n(w.height_mae, unit=" m")),
        _row("fragmentation", _n(w.fragmentation, 2, " predicted walls per matched true wall")),
        "",
        "Wall endpoints (CVPR Scan-to-BIM): %d true, %d predicted" % (
            e.endpoints.truth_endpoints, e.endpoints.result_endpoints),
        "  %-8s %7s %7s %7s %8s" % ("radius", "P", "R", "F1", "matched"),
    ]
    for s in e.endpoints.radii:
        lines.append("  %-8s %7s %7s %7s %8d" % (
            "%g cm" % round(100 * s.radius, 3), _n(s.precision), _n(s.recall), _n(s.f1), s.matched))
    lines += ["", "Openings: one-to-one within %g m in plan" % e.settings.opening_distance,
              "  %-8s %5s %6s %7s %6s %6s %6s %8s %8s %8s %6s" % (
                  "kind", "true", "pred.", "matched", "P", "R", "F1", "width", "height", "sill", "host")]
    for o in (e.doors, e.windows):
        lines.append("  %-8s %5d %6d %7d %6s %6s %6s %8s %8s %8s %6s" % (
            o.kind + "s", o.truth_openings, o.result_openings, o.matched, _n(o.precision), _n(o.recall),
            _n(o.f1), _n(o.width_mae, unit=" m"), _n(o.height_mae, unit=" m"), _n(o.sill_mae, unit=" m"),
            _n(o.host_accuracy)))
    lines.append("  (width, height and sill are MAE; host is the host accuracy)")
    for o in (e.doors, e.windows):
        if o.matched:
            lines.append("  %s: bias (mean of predicted minus true) width %s, height %s" % (
                o.kind + "s", _signed(o.width_bias), _signed(o.height_bias)))
        if o.unseen:
            lines.append("  %s: %d matched with an edge no station saw; MAE over the edges seen: width %s, "
                         "height %s, sill %s" % (o.kind + "s", o.unseen, _n(o.width_mae_seen, unit=" m"),
                                                 _n(o.height_mae_seen, unit=" m"), _n(o.sill_mae_seen, unit=" m")))
        if o.reach_edges:
            lines.append("  %s: %d of %d unseen edges given a reach lie within it (within %g m)" % (
                o.kind + "s", o.reach_held, o.reach_edges, e.settings.reach_tolerance))
    lv = e.levels
    lines += ["", "Levels: %d true, %d predicted, %d matched within %g m" % (
        lv.truth_levels, lv.result_levels, lv.matched_levels, e.settings.level_tolerance),
        _row("floor MAE / largest error", "%s / %s" % (_n(lv.floor_mae, unit=" m"), _n(lv.floor_max_error, unit=" m"))),
        _row("ceiling MAE / largest error", "%s / %s" % (
            _n(lv.ceiling_mae, unit=" m"), _n(lv.ceiling_max_error, unit=" m")))]
    for err in lv.levels:
        lines.append(_row("%s = %s" % (err.truth_level, err.result_level), "floor %s, ceiling %s" % (
            _signed(err.floor_error), _signed(err.ceiling_error))))
    lines.append("")
    r = e.rooms
    if r is None:
        lines.append("Rooms: not compared (both hand-offs need rooms.geojson)")
    else:
        lines += [
            "Rooms: %d true, %d predicted, %d matched (IoU >= %g)" % (
                r.truth_rooms, r.result_rooms, r.matched, e.settings.room_min_iou),
            _row("precision / recall", "%s / %s" % (_n(r.precision), _n(r.recall))),
            _row("IoU mean of matched / overall", "%s / %s" % (_n(r.mean_iou), _n(r.overall_iou))),
            _row("interior volume MAE / MRE", "%s / %s" % (_n(r.volume_mae, unit=" m³"), _pct(r.volume_mre))),
        ]
    return "\n".join(lines)
