"""The settings mechanism: declared sections, validated files, commented defaults."""
import dataclasses
import tomllib

import pytest

from scan2bim import settings as s
from scan2bim.errors import ConfigError


@pytest.fixture
def demo(monkeypatch):
    """A settings section of its own, registered only for the test."""
    s.sections()        # every real section registered first: the copy restored afterwards must hold them all
    monkeypatch.setattr(s, "_SECTIONS", dict(s._SECTIONS))

    @s.section("demo")
    @dataclasses.dataclass(frozen=True)
    class DemoSettings:
        """Demo stage: a few thresholds."""

        voxel: float = s.setting(0.02, "Voxel size in metres.", low=0.001, high=1.0)
        min_points: int = s.setting(50, "Fewest points a plane needs.", low=1)
        method: str = s.setting("ransac", "Plane fitting method.", choices=("ransac", "region"))
        keep_noise: bool = s.setting(False, "Keep isolated points.")
        axes: tuple = s.setting((0.0, 90.0), "Preferred wall directions in degrees.")

    return DemoSettings


def test_defaults_are_used_where_the_file_says_nothing(demo):
    assert s.load_settings(text="").get("demo") == demo()


def test_a_file_and_overrides_change_values_in_that_order(demo, tmp_path):
    path = tmp_path / "site.toml"
    path.write_text("[demo]\nvoxel = 0.05\nmin_points = 80\naxes = [0.0, 45.0]\n", encoding="utf-8")
    got = s.load_settings(path, overrides={"demo.min_points": 120}).get("demo")
    assert (got.voxel, got.min_points, got.axes) == (0.05, 120, (0.0, 45.0))


def test_an_integer_for_a_float_setting_becomes_a_float(demo):
    got = s.load_settings(text="[demo]\nvoxel = 1\n").get("demo")
    assert got.voxel == 1.0 and isinstance(got.voxel, float)


def test_an_unknown_section_is_rejected_with_the_list_of_sections(demo):
    with pytest.raises(ConfigError) as caught:
        s.load_settings(text="[dmeo]\nvoxel = 0.05\n")
    message = str(caught.value)
    assert "unknown settings section [dmeo]" in message and "demo" in message.split("the sections are:")[1]


def test_an_unknown_key_is_rejected_with_the_list_of_keys(demo):
    with pytest.raises(ConfigError, match=r"unknown setting 'voxels' in \[demo\] of the settings; the settings there "
                                          r"are: voxel, min_points, method, keep_noise, axes"):
        s.load_settings(text="[demo]\nvoxels = 0.05\n")


@pytest.mark.parametrize("line, words", [
    ("voxel = 0.0001", "[demo] voxel in the settings is 0.0001; it must be at least 0.001"),
    ("voxel = 5.0", "[demo] voxel in the settings is 5.0; it must be at most 1.0"),
    ("min_points = 0", "[demo] min_points in the settings is 0; it must be at least 1"),
    ("voxel = \"0.05\"", "[demo] voxel in the settings must be a number, not '0.05'"),
    ("min_points = 2.5", "[demo] min_points in the settings must be a whole number, not 2.5"),
    ("voxel = true", "must be a number, not True"),
    ("voxel = nan", "[demo] voxel in the settings must be a finite number"),
    ("keep_noise = 1", "[demo] keep_noise in the settings must be true or false, not 1"),
    ("method = \"hough\"", "[demo] method in the settings is 'hough'; it must be one of 'ransac', 'region'"),
    ("axes = 90.0", "[demo] axes in the settings must be a list, not 90.0"),
])
def test_a_bad_value_is_rejected_naming_the_section_and_key(demo, line, words):
    with pytest.raises(ConfigError) as caught:
        s.load_settings(text="[demo]\n" + line + "\n")
    assert words in str(caught.value)


def test_a_section_that_is_not_a_table_is_rejected(demo):
    with pytest.raises(ConfigError, match=r"\[demo\] must be a table"):
        s.load_settings(text="demo = 3\n")


def test_invalid_toml_and_a_missing_file_are_config_errors(demo, tmp_path):
    with pytest.raises(ConfigError, match="is not valid TOML"):
        s.load_settings(text="[demo\n")
    with pytest.raises(ConfigError, match="cannot read the settings file"):
        s.load_settings(tmp_path / "missing.toml")


def test_a_section_must_be_a_frozen_dataclass(monkeypatch):
    s.sections()
    monkeypatch.setattr(s, "_SECTIONS", dict(s._SECTIONS))
    with pytest.raises(TypeError, match="must be a frozen dataclass"):
        @s.section("loose")
        @dataclasses.dataclass
        class Loose:
            x: float = 1.0


def test_the_default_toml_parses_back_to_the_defaults(demo):
    text = s.defaults_toml()
    parsed = tomllib.loads(text)
    assert parsed["demo"] == {"voxel": 0.02, "min_points": 50, "method": "ransac", "keep_noise": False,
                              "axes": [0.0, 90.0]}
    assert s.load_settings(text=text) == s.load_settings()


def test_the_default_toml_explains_each_setting_with_its_range(demo):
    text = s.defaults_toml()
    assert "# Voxel size in metres. Range: 0.001 to 1.0.\nvoxel = 0.02" in text
    assert "# Fewest points a plane needs. Range: 1 to -.\nmin_points = 50" in text
    assert "# Plane fitting method. One of: ransac, region.\nmethod = \"ransac\"" in text


def test_settings_get_names_the_known_sections_for_a_typo(demo):
    with pytest.raises(KeyError, match="demo"):
        s.load_settings().get("dmeo")


def test_settings_as_plain_data_for_the_manifest(demo):
    assert s.load_settings().to_dict()["demo"]["axes"] == (0.0, 90.0)
