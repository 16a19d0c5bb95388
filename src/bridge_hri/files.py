"""Reading and writing trajectory files, and the built-in scenarios shipped as package data."""

from __future__ import annotations

import json
import os
import tempfile
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from bridge_hri.errors import TrajectoryError
from bridge_hri.scene import Scene, scene_from_dict

SCENARIO_PACKAGE = "bridge_hri.scenarios"


def scenario_names() -> list[str]:
    """Names of the built-in scenarios (package data ``scenarios/*.yaml``)."""
    root = resources.files(SCENARIO_PACKAGE)
    return sorted(p.name[:-5] for p in root.iterdir() if p.name.endswith(".yaml"))


def _read_mapping(text: str, source: str) -> Any:
    try:
        if source.endswith(".json"):
            return json.loads(text)
        return yaml.safe_load(text)
    except json.JSONDecodeError as e:
        raise TrajectoryError(f"not valid JSON (line {e.lineno}): {e.msg}", source=source) from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f" (line {mark.line + 1})" if mark is not None else ""
        raise TrajectoryError(f"not valid YAML{line}: {getattr(e, 'problem', e)}",
                              source=source) from None


def load_scene(ref: str | os.PathLike[str], *, relative_to: Path | None = None) -> Scene:
    """Load a trajectory file (YAML or JSON), or a built-in scenario by name.

    A path that exists wins over a scenario of the same name; ``relative_to`` resolves relative
    paths (case files name trajectories relative to themselves).
    """
    path = Path(ref)
    if relative_to is not None and not path.is_absolute():
        path = relative_to / path
    if path.is_file():
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as e:
            raise TrajectoryError(f"cannot read: {e.strerror}", source=str(path)) from None
        return scene_from_dict(_read_mapping(text, str(path)), str(path))
    name = str(ref)
    if name in scenario_names():
        res = resources.files(SCENARIO_PACKAGE).joinpath(f"{name}.yaml")
        return scene_from_dict(yaml.safe_load(res.read_text(encoding="utf-8")), f"scenario:{name}")
    raise TrajectoryError(
        f"no such file, and not a built-in scenario ({', '.join(scenario_names())})",
        source=str(path))


def atomic_write(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` via a temporary file and rename: never a half-written file."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def dump_scene(scene: Scene, fmt: str = "yaml") -> str:
    data = scene.to_dict()
    if fmt == "json":
        return json.dumps(data, indent=2) + "\n"
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=None, width=100)


def save_scene(scene: Scene, path: str | os.PathLike[str]) -> None:
    """Save as YAML, or JSON when the name ends in .json; atomically."""
    p = Path(path)
    atomic_write(p, dump_scene(scene, "json" if p.suffix == ".json" else "yaml"))
