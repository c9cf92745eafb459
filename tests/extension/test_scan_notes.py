"""What the scan could not show stays with the element: a note in its Comments, never over a user's comment."""
from tests.extension.revit_import_helpers import by_tag, lib_session, modified_sample, run
from tests.revit_mock.harness import folder, yes


def _hide_an_edge(docs):
    props = docs["windows.geojson"]["features"][0]["properties"]
    props["unseen_edges"], props["unseen_reach"], props["confidence"] = ["end"], {"end": 0.35}, 0.75
    return props["id"]


def _tagged(session, doc, kind):
    """The elements the import tagged as ``kind`` ("wall", "window" or "door"), by hand-off id."""
    from scan2bim_revit.tagging import read_tag
    elements = session.DB.FilteredElementCollector(doc).WhereElementIsNotElementType().ToElements()
    return dict((read_tag(e)[1], e) for e in elements if read_tag(e) is not None and read_tag(e)[0] == kind)


def _comments(outcome, key):
    """Each tagged element's Comments (key "walls", "windows" or "doors"), by hand-off id."""
    return dict((hid, item["comments"]) for hid, item in by_tag(outcome.state, key).items())


def _set_comment(doc, kind, hid, text):
    """Type ``text`` into an element's Comments, as a user would in Revit."""
    with lib_session(doc=doc) as session:
        DB = session.DB
        t = DB.Transaction(doc, "user edit")
        t.Start()
        _tagged(session, doc, kind)[hid].get_Parameter(DB.BuiltInParameter.ALL_MODEL_INSTANCE_COMMENTS).Set(text)
        t.Commit()


def test_a_window_with_an_edge_the_scan_did_not_see_carries_the_note_in_its_comments(tmp_path):
    ids = []
    sample = modified_sample(tmp_path / "handoff", lambda docs: ids.append(_hide_an_edge(docs)))
    walls = run("ImportWalls", [folder(sample), yes()])
    outcome = run("ImportWindows", [folder(sample), yes()], doc=walls.doc)
    comments = _comments(outcome, "windows")
    assert comments[ids[0]] == ("Scan2BIM: the scan did not see its end edge (it may reach 0.35 m farther at its "
                                "end): check the size on site")
    assert all(text == "" for hid, text in comments.items() if hid != ids[0])


def test_importing_again_keeps_a_comment_written_in_revit_and_says_so(tmp_path):
    ids = []
    sample = modified_sample(tmp_path / "handoff", lambda docs: ids.append(_hide_an_edge(docs)))
    first = run("ImportAll", [folder(sample), yes()])
    _set_comment(first.doc, "window", ids[0], "measured on site: 1.20 m")
    second = run("ImportAll", [folder(sample), yes()], doc=first.doc)
    assert _comments(second, "windows")[ids[0]] == "measured on site: 1.20 m"
    details = [row[4] for row in second.result.output.tables[0]["rows"] if row[2] == ids[0]]
    assert any("Comments were written in Revit and are kept" in d for d in details), details


def test_a_note_whose_edge_a_new_scan_saw_is_cleared_on_the_next_import(tmp_path):
    ids = []
    hidden = modified_sample(tmp_path / "handoff", lambda docs: ids.append(_hide_an_edge(docs)))
    first = run("ImportAll", [folder(hidden), yes()])
    seen = modified_sample(tmp_path / "handoff", lambda docs: None)     # the same hand-off, the edge now seen
    second = run("ImportAll", [folder(seen), yes()], doc=first.doc)
    assert _comments(second, "windows")[ids[0]] == ""
    rows = [row for row in second.result.output.tables[0]["rows"] if row[2] == ids[0]]
    assert rows[0][0] == "updated" and "comments" in rows[0][4] and "cleared" in rows[0][4]


def test_a_wall_of_assumed_thickness_says_so_in_its_comments_and_in_the_report(tmp_path):
    def assume(docs):
        props = docs["walls.geojson"]["features"][0]["properties"]
        props["width_assumed"] = True
        ids.append(props["id"])

    ids = []
    sample = modified_sample(tmp_path / "handoff", assume)
    outcome = run("ImportWalls", [folder(sample), yes()])
    comments = _comments(outcome, "walls")
    assert comments[ids[0]].startswith("Scan2BIM: its thickness (") and "is assumed" in comments[ids[0]]
    assert all(text == "" for hid, text in comments.items() if hid != ids[0])
    details = [row[4] for row in outcome.result.output.tables[0]["rows"] if row[2] == ids[0]]
    assert "is assumed: the scan did not show its other face: check it on site" in details[0]
