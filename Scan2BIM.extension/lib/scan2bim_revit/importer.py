# -*- coding: utf-8 -*-
"""The flows the buttons call: plan, then import walls, openings, or all.

Every function takes the Revit document first and explicitly; nothing here
reads ``revit.doc`` or keeps Revit state between calls. :func:`plan_import`
only reads the model (and raises :class:`~scan2bim_revit.errors.SetupError`
for a missing family or a wrong setting); the ``import_*`` functions change it
inside one transaction group and return an
:class:`~scan2bim_revit.report.ImportReport`, or raise
:class:`~scan2bim_revit.transactions.ImportFailed` after rolling back.
"""
from scan2bim_revit import levels as levels_mod
from scan2bim_revit import openings, scan_notes, tagging, walls, wall_types
from scan2bim_revit.missing_elements import handle_missing, missing_ids
from scan2bim_revit.placement import describe_placement, plan_origin
from scan2bim_revit.report import CREATED, SKIPPED, UNCHANGED, UPDATED, ImportReport
from scan2bim_revit.transactions import ImportFailed, ItemFailed, run_group, run_step
from scan2bim_revit.units import millimetres, to_metres

OPENING_KINDS = {"windows": "window", "doors": "door"}
SHORT_WALL_REASON = "shorter than Revit's short-curve tolerance ({:.2f} mm)"


def _usable_walls(doc, handoff):
    return [w for w in handoff.items("walls") if not walls.is_too_short(doc, w)]


def _short_reason(doc):
    return SHORT_WALL_REASON.format(to_metres(doc.Application.ShortCurveTolerance) * 1000.0)


def _wall_steps(doc, handoff, options, report):
    found = run_step(doc, "Scan2BIM: levels", report,
                     lambda: levels_mod.ensure_levels(doc, handoff, options, report))
    usable = _usable_walls(doc, handoff)
    types = run_step(doc, "Scan2BIM: wall types", report,
                     lambda: wall_types.ensure_wall_types(doc, [w["width"] for w in usable],
                                                          options.base_wall_type, report))
    run_step(doc, "Scan2BIM: walls", report,
             lambda: _place_walls(doc, handoff, found, types, options, report))


def _place_walls(doc, handoff, found_levels, types, options, report):
    tagged = tagging.find_tagged(doc, "wall", handoff.source)
    origin = plan_origin(doc, options)
    for item in handoff.items("walls"):
        try:
            _place_wall(doc, handoff, item, tagged, found_levels, types, options, report, origin)
        except Exception as error:
            raise ItemFailed("wall", item["id"], error)
    handle_missing(doc, "wall", tagged, handoff.items("walls"), handoff.source, options.delete_missing, report)


def _place_wall(doc, handoff, item, tagged, found_levels, types, options, report, origin):
    if walls.is_too_short(doc, item):
        report.add(SKIPPED, "wall", item["id"], None, _short_reason(doc))
        return
    wall_type = types[millimetres(item["width"])]
    level = found_levels[item["level"]]
    existing = tagged.get(item["id"])
    note = scan_notes.wall_note(item)
    if existing is not None:
        changes = walls.update_wall(doc, existing, item, wall_type, level, options, origin)
        notes = _scan_note(existing, note, changes, told=True)
        if changes:
            report.add(UPDATED, "wall", item["id"], existing, _with_notes("changed: " + ", ".join(changes), notes))
        else:
            report.add(UNCHANGED, "wall", item["id"], existing, _with_notes("already up to date", notes))
        return
    wall = walls.create_wall(doc, item, wall_type, level, options, origin)
    notes = _scan_note(wall, note, None, told=True)
    tagging.tag_element(wall, "wall", item["id"], handoff.source)
    report.add(CREATED, "wall", item["id"], wall, _with_notes("{}, {:.2f} m high".format(
        wall_types.wall_type_name(item["width"]), item["height"]), notes))


def _scan_note(element, note, changes, told=False):
    """Write ``note`` (what the scan could not show) in ``element``'s Comments (:mod:`.scan_notes`); an update's
    ``changes`` get ``"comments"`` when they changed. Returns what the report says of it: the note itself
    where it was written and ``told`` (the report says nothing else of it), else whether a comment written
    in Revit was kept or the old note cleared."""
    outcome = scan_notes.write_note(element, note)
    if changes is not None and outcome in (scan_notes.WRITTEN, scan_notes.CLEARED):
        changes.append("comments")
    if outcome == scan_notes.WRITTEN and told:
        return [note]
    said = scan_notes.report_note(outcome, note)
    return [said] if said else []


def _opening_step(doc, handoff, kind, options, report):
    base = None
    if handoff.items(kind):
        base = openings.find_symbol(doc, OPENING_KINDS[kind], options.type_label(OPENING_KINDS[kind]))
    run_step(doc, "Scan2BIM: " + kind, report,
             lambda: _place_openings(doc, handoff, kind, base, options, report))


def _place_openings(doc, handoff, kind, base, options, report):
    item_kind = OPENING_KINDS[kind]
    hosts = tagging.find_tagged(doc, "wall", handoff.source)
    tagged = tagging.find_tagged(doc, item_kind, handoff.source)
    tolerance = doc.Application.VertexTolerance
    origin = plan_origin(doc, options)
    for item in handoff.items(kind):
        try:
            _place_opening(doc, handoff, item, item_kind, base, hosts, tagged, tolerance, report, origin)
        except Exception as error:
            raise ItemFailed(item_kind, item["id"], error)
    handle_missing(doc, item_kind, tagged, handoff.items(kind), handoff.source, options.delete_missing, report)


def _with_notes(text, notes):
    return "; ".join([text] + list(notes))


def _place_opening(doc, handoff, item, kind, base, hosts, tagged, tolerance, report, origin):
    host = hosts.get(item["host_wall_id"])
    if host is None:
        report.add(SKIPPED, kind, item["id"], None,
                   "host wall {} is not in the model (import the walls first); "
                   "not placed unhosted".format(item["host_wall_id"]))
        return
    level = doc.GetElement(host.LevelId)
    existing = tagged.get(item["id"])
    note = ""
    if existing is not None and existing.Host.Id != host.Id:
        doc.Delete(existing.Id)
        existing, note = None, "moved to host {}; ".format(item["host_wall_id"])
    if existing is not None:
        changes, notes = openings.update_opening(doc, existing, item, base, kind, level, report, tolerance,
                                                 origin)
        notes = notes + _scan_note(existing, scan_notes.opening_note(item), changes, told=True)
        if changes:
            report.add(UPDATED, kind, item["id"], existing, _with_notes("changed: " + ", ".join(changes), notes))
        else:
            report.add(UNCHANGED, kind, item["id"], existing, _with_notes("already up to date", notes))
        return
    instance, notes = openings.create_opening(doc, item, base, kind, host, level, report, origin)
    notes = notes + _scan_note(instance, scan_notes.opening_note(item), None)      # its notes say it already
    tagging.tag_element(instance, kind, item["id"], handoff.source)
    report.add(CREATED, kind, item["id"], instance, _with_notes("{}{} in wall {}, sill {:.2f} m".format(
        note, openings.opening_type_name(item["width"], item["height"]), item["host_wall_id"], item["sill"]),
        notes))


def _run(doc, title, action):
    report = ImportReport()
    try:
        run_group(doc, title, lambda: action(report))
    except ImportFailed as failure:
        report.failure = str(failure)
        failure.report = report
        raise
    return report


def import_walls(doc, handoff, options):
    """Levels, wall types and walls of ``handoff`` (one undo)."""
    return _run(doc, "Scan2BIM: import walls",
                lambda report: _wall_steps(doc, handoff, options, report))


def import_openings(doc, handoff, kind, options):
    """The ``'windows'`` or ``'doors'`` of ``handoff``, into walls tagged earlier (one undo)."""
    if kind not in OPENING_KINDS:
        raise ValueError("kind must be 'windows' or 'doors', not {!r}".format(kind))
    return _run(doc, "Scan2BIM: import " + kind,
                lambda report: _opening_step(doc, handoff, kind, options, report))


def import_all(doc, handoff, options):
    """Walls, then windows, then doors, in one transaction group (one undo)."""
    def steps(report):
        _wall_steps(doc, handoff, options, report)
        for kind in ("windows", "doors"):
            if handoff.items(kind) or tagging.find_tagged(doc, OPENING_KINDS[kind], handoff.source):
                _opening_step(doc, handoff, kind, options, report)
    return _run(doc, "Scan2BIM: import all", steps)


def plan_import(doc, handoff, kinds, options):
    """What an import of ``kinds`` would do, as lines of text; changes nothing.

    Raises :class:`~scan2bim_revit.errors.SetupError` when the import could not
    run (no base wall type, family not loaded, wrong level mapping).
    """
    lines = [describe_placement(doc, options)]
    host_ids = set(tagging.find_tagged(doc, "wall", handoff.source))
    if "walls" in kinds:
        lines.extend(_plan_walls(doc, handoff, options))
        host_ids.update(w["id"] for w in _usable_walls(doc, handoff))
    for kind in ("windows", "doors"):
        if kind in kinds:
            lines.extend(_plan_openings(doc, handoff, kind, options, host_ids))
    return lines


def _plan_walls(doc, handoff, options):
    lines = []
    for level in handoff.levels:
        match, how = levels_mod.match_level(doc, level, options)
        lines.append("Level '{}': {}".format(level["name"], "use existing, " + how if match is not None
                                              else "create at {:.3f} m".format(level["elevation"])))
    usable = _usable_walls(doc, handoff)
    existing, missing = wall_types.planned_types(doc, [w["width"] for w in usable])
    if missing:
        wall_types.find_base_type(doc, options.base_wall_type)
    lines.append("Wall types: {} to create{}, {} to reuse".format(
        len(missing), " (" + ", ".join(sorted(missing)) + ")" if missing else "", len(existing)))
    tagged = tagging.find_tagged(doc, "wall", handoff.source)
    updates = len([w for w in usable if w["id"] in tagged])
    short = len(handoff.items("walls")) - len(usable)
    lines.append("Walls: {} to create, {} to update in place, {} to skip ({})".format(
        len(usable) - updates, updates, short, _short_reason(doc)))
    lines.extend(_plan_missing("Walls", tagged, handoff.items("walls"), options))
    return lines


def _plan_missing(title, tagged, items, options):
    gone = missing_ids(tagged, items)
    if not gone:
        return []
    fate = ("to DELETE (setting 'delete elements no longer in the hand-off' is on)" if options.delete_missing
            else "to leave in the model and report")
    return ["{} tagged from this scan but no longer in the hand-off: {} {} ({})".format(
        title, len(gone), fate, ", ".join(gone))]


def _plan_openings(doc, handoff, kind, options, host_ids):
    items = handoff.items(kind)
    item_kind = OPENING_KINDS[kind]
    tagged = tagging.find_tagged(doc, item_kind, handoff.source)
    missing_lines = _plan_missing(kind.capitalize(), tagged, items, options)
    if not items:
        return ["{}: none in the hand-off".format(kind.capitalize())] + missing_lines
    base = openings.find_symbol(doc, item_kind, options.type_label(item_kind))
    hosted = [i for i in items if i["host_wall_id"] in host_ids]
    updates = len([i for i in hosted if i["id"] in tagged])
    existing, missing = openings.planned_types(doc, base, item_kind, hosted)
    sizing = ("{} new size types, {} reused".format(len(missing), len(existing))
              if openings.sizes_by_type(base) else "sizes set per instance")
    return ["{}: {} to place with '{}' ({}), {} to update in place, {} to skip (host wall not in the model)".format(
        kind.capitalize(), len(hosted) - updates, openings.symbol_label(base), sizing, updates,
        len(items) - len(hosted))] + missing_lines
