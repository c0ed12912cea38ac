"""The package against the CLI: for every shipped vessel and every command the
package has, ``to_dict()`` equals ``hydro CMD VESSEL --format json`` exactly,
the warnings equal the CLI's ``hydro: warning:`` lines and the notes its
``hydro: note:`` lines, a failed check is the CLI's exit status 1, and an
error is the exception of its kind with the CLI's one-line message.

The CLI is ``$HYDRO_BIN``, else the repository's ``target/release/hydro``.
"""

import json
import math
import os
import pathlib
import subprocess
import warnings

import pytest

import hydro

ROOT = pathlib.Path(__file__).resolve().parents[2]
HYDRO = os.environ.get("HYDRO_BIN", str(ROOT / "target" / "release" / "hydro"))
VESSELS = sorted((ROOT / "vessels").glob("*.toml"))
ERROR = "hydro: error: "


def cli(*args):
    """Exit status, JSON (None unless printed), warnings, notes, error line."""
    run = subprocess.run([HYDRO, *map(str, args), "--format", "json"], capture_output=True, text=True)
    lines = run.stderr.splitlines()
    said = lambda tag: [l[len(tag):] for l in lines if l.startswith(tag)]
    errors = said(ERROR)
    return (
        run.returncode,
        json.loads(run.stdout) if run.stdout.strip() else None,
        said("hydro: warning: "),
        said("hydro: note: "),
        errors[0] if errors else None,
    )


def python(call):
    """What the package gives: (report or exception, warnings)."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            result = call()
        except hydro.HydroError as e:
            result = e
    said = [str(w.message) for w in caught if issubclass(w.category, hydro.HydroWarning)]
    return result, said


COMMANDS = {
    "gm": lambda v: v.gm(),
    "periods": lambda v: v.periods(),
    "restoring": lambda v: v.restoring(),
}


def test_the_shipped_vessels_are_there():
    assert len(VESSELS) >= 20, VESSELS


@pytest.mark.parametrize("command", sorted(COMMANDS))
@pytest.mark.parametrize("path", VESSELS, ids=[p.stem for p in VESSELS])
def test_every_command_on_every_shipped_vessel_is_the_cli_s(path, command):
    code, printed, cli_warnings, cli_notes, error = cli(command, path)
    loaded, load_warnings = python(lambda: hydro.Vessel.load(path))
    if isinstance(loaded, hydro.HydroError):
        assert code == 2 and str(loaded) == error, (code, error, loaded)
        return
    result, said = python(lambda: COMMANDS[command](loaded))
    assert load_warnings + said == cli_warnings
    if code == 2:
        assert isinstance(result, hydro.HydroError), result
        assert str(result) == error
        return
    assert code in (0, 1), (code, error)
    assert isinstance(result, hydro.Report)
    assert result.to_dict() == printed
    assert result.notes == cli_notes
    assert result.check_failed == (code == 1)
    assert json.loads(result.to_json()) == printed


def test_the_text_of_a_vessel_file_reads_as_the_file():
    path = ROOT / "vessels" / "tanker.toml"
    text = path.read_text()
    from_text = hydro.Vessel.from_text(text, path)
    assert from_text.periods().to_dict() == hydro.Vessel.load(path).periods().to_dict()
    assert from_text.name == "MSS tanker (WAMIT)"


def test_the_options_are_the_cli_s():
    tanker = hydro.Vessel.load(ROOT / "vessels" / "tanker.toml")
    for about in ("cf", "cg", "co"):
        code, printed, _, _, _ = cli("periods", ROOT / "vessels" / "tanker.toml", "--about", about, "--start", "0.3")
        assert code == 0
        assert tanker.periods(about=about, start=0.3).to_dict() == printed
    code, printed, _, _, _ = cli("gm", ROOT / "vessels" / "ship.toml", "--gmt-min", "5", "--gml-min", "1")
    report = hydro.Vessel.load(ROOT / "vessels" / "ship.toml").gm(gmt_min=5.0, gml_min=1.0)
    assert report.to_dict() == printed and report.check_failed == (code == 1)
    assert code == 1, "a GM_T of 5 m is asked for: the check fails"
    with pytest.raises(hydro.OptionsError, match="about"):
        tanker.periods(about="bow")
    for bad in (math.nan, math.inf, -1.0):
        with pytest.raises(hydro.OptionsError, match="--gmt-min"):
            tanker.gm(gmt_min=bad)
    with pytest.raises(hydro.OptionsError, match="--start"):
        tanker.periods(start=0.0)
    # Between loading conditions: a draught outside them is the physics'
    # refusal, with the CLI's message once.
    drafts = ROOT / "vessels" / "barge-drafts.toml"
    code, printed, _, _, _ = cli("periods", drafts, "--draft", "2.5")
    assert code == 0 and hydro.Vessel.load(drafts).periods(draft=2.5).to_dict() == printed
    code, _, _, _, error = cli("periods", drafts, "--draft", "100")
    assert code == 2 and error.count("outside the loading conditions") == 1, error
    with pytest.raises(hydro.PhysicsError) as caught:
        hydro.Vessel.load(drafts).periods(draft=100.0)
    assert str(caught.value) == error
    code, _, _, _, error = cli("periods", ROOT / "vessels" / "tanker.toml", "--draft", "10")
    with pytest.raises(hydro.OptionsError) as caught:
        tanker.periods(draft=10.0)
    assert code == 2 and str(caught.value) == error


@pytest.mark.parametrize("path", VESSELS, ids=[p.stem for p in VESSELS])
def test_restoring_about_a_point_at_an_attitude_is_the_cli_s(path):
    options = [("cf", None, None, None), ((10.0, -2.5, 1.0), 0.5, 3.0, -1.5), ("co", None, 5.0, None)]
    for about, z, phi, theta in options:
        args = ["restoring", path, "--about", about if isinstance(about, str) else ",".join(map(str, about))]
        for name, value in (("z", z), ("phi", phi), ("theta", theta)):
            if value is not None:
                args += [f"--{name}", str(value)]
        code, printed, _, _, error = cli(*args)
        loaded, _ = python(lambda: hydro.Vessel.load(path))
        if isinstance(loaded, hydro.HydroError):
            assert code == 2
            continue
        result, _ = python(lambda: loaded.restoring(about=about, z=z, phi=phi, theta=theta))
        if code == 2:
            assert isinstance(result, hydro.HydroError) and str(result) == error, (result, error)
        else:
            assert result.to_dict() == printed


def test_a_broken_file_raises_input_error_with_its_place(tmp_path):
    broken = tmp_path / "broken.toml"
    broken.write_text('name = "x"\nkind = "surface"\n[particulars]\nmass = "heavy"\n')
    code, _, _, _, error = cli("gm", broken)
    assert code == 2
    with pytest.raises(hydro.InputError) as caught:
        hydro.Vessel.load(broken)
    assert str(caught.value) == error
    assert caught.value.file == str(broken)
    assert caught.value.line == 4, error


def test_attributes_are_the_dict_s_keys():
    report = hydro.Vessel.load(ROOT / "vessels" / "tanker.toml").periods()
    assert report.decoupled == report.to_dict()["decoupled"]
    assert report.schema_version == report.to_dict()["schema_version"]
    with pytest.raises(AttributeError):
        report.no_such_key


def test_the_documented_example_runs(capsys, monkeypatch):
    # docs/python.md's example, from the repository's root as it says.
    page = (ROOT / "docs" / "python.md").read_text()
    example = page.split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(ROOT)
    exec(compile(example, "docs/python.md", "exec"), {})
    printed = capsys.readouterr().out.split()
    tanker = hydro.Vessel.load(ROOT / "vessels" / "tanker.toml")
    assert printed == [repr(tanker.periods().decoupled["heave"]["T_s"]), repr(tanker.gm().check_failed)]


def test_the_readme_s_one_line_example_prints_the_tanker_s_heave_period():
    import shlex
    import sys

    readme = (ROOT / "README.md").read_text()
    line = next(l for l in readme.splitlines() if l.startswith("python -c "))
    args = shlex.split(line)
    run = subprocess.run([sys.executable, *args[1:]], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    code, printed, _, _, _ = cli("periods", ROOT / "vessels" / "tanker.toml")
    assert float(run.stdout) == printed["decoupled"]["heave"]["T_s"]
