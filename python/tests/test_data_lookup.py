"""The bundled data: found next to the library without any setting, overridden by
$HZDHLIP_DATA, and a clear error (exit 2, naming the folder) when that names no data."""
import os
import shutil
import subprocess

import hzdhlip


def run_tool(env_data):
    tool = os.environ.get("HZDHLIP_CLI") or shutil.which("hzdhlip")
    env = dict(os.environ)
    env.pop("HZDHLIP_DATA", None)
    if env_data is not None:
        env["HZDHLIP_DATA"] = str(env_data)
    return subprocess.run([tool, "model", "--json"], capture_output=True, text=True, env=env)


def test_found_without_settings():
    assert "HZDHLIP_DATA" not in os.environ or os.environ["HZDHLIP_DATA"] == ""
    d = hzdhlip.data_dir()
    assert (d / "models" / "adam" / "scene.xml").is_file()
    assert d.name == "hzdhlip" and d.parent.name == "share"
    assert run_tool(None).returncode == 0


def test_environment_variable_overrides(tmp_path):
    copy = tmp_path / "data"
    shutil.copytree(hzdhlip.data_dir() / "models", copy / "models")
    assert run_tool(copy).returncode == 0
    missing = tmp_path / "no_data_here"
    r = run_tool(missing)
    assert r.returncode == 2 and str(missing) in r.stderr and r.stdout == ""
