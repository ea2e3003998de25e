#!/usr/bin/env python3
"""Fails when a source file includes a header of a layer it may not use.

The layers are those of docs/architecture.md ("Layers the build enforces"). Each layer owns some
source folders and some header prefixes (the folder under include/ a header lives in); a file may
include headers of its own layer and of the layers it is allowed to use, nothing else. Tests,
benchmarks and examples may use every layer and are not checked.

    scripts/check-layers.py [--root DIR]

Prints one line per offending include, FILE:LINE: ..., and exits 1 if there is any; 0 otherwise.
CTest runs it as `layers.includes`, and runs it on a tree with a deliberately wrong include
(`layers.catches_a_wrong_include`, which must fail).
"""

import argparse
import re
import sys
from pathlib import Path

# name: (source folders, header prefixes, layers it may use besides itself)
RUNTIME = ["core", "xml", "top", "semantics", "proxy"]
LAYERS = {
    "core": (["interfaces", "runtime/core"], ["rapteam/interfaces/", "rapteam/core/"], []),
    "xml": (["runtime/xml"], ["rapteam/xml/"], ["core"]),
    "top": (["runtime/top"], ["rapteam/top/"], ["core", "xml"]),
    "semantics": (
        ["runtime/semantics"],
        ["rapteam/state/", "rapteam/coordination/", "rapteam/allocation/", "rapteam/autonomy/",
         "rapteam/semantics/"],
        ["core", "xml", "top"],
    ),
    "proxy": (["runtime/proxy"], ["rapteam/proxy/", "rapteam/comm/"], RUNTIME[:4]),
    # Proxies across processes: the wire codec, links and the transports over them.
    "net": (["runtime/net"], ["rapteam/net/", "rapteam/wire/"], RUNTIME),
    # A proxy's journal in SQLite (issue 14): above net, whose codec stores its messages.
    "journal": (["runtime/journal"], ["rapteam/journal/"], RUNTIME + ["net"]),
    # People's pages (issue 15): the HTTP/WebSocket server, tokens, the team view of a proxy.
    "web": (["runtime/web"], ["rapteam/web/"], RUNTIME),
    "harness": (["runtime/harness", "runtime/testing"], ["rapteam/testing/", "rapteam/testing.hpp"],
                RUNTIME),
    "command": (["runtime/command"], ["rapteam/command/"], ["core"]),
    # The coordination libraries are plain: usable without any proxy.
    "sdv": (["adapters/sdv/src", "adapters/sdv/include"], ["rapteam/sdv/"], ["core"]),
    "camera": (["adapters/camera/src", "adapters/camera/include"], ["rapteam/camera/"], ["core"]),
    "sdv_adapter": (["adapters/sdv/adapter"], ["rapteam/sdv_adapter/"], RUNTIME + ["sdv"]),
    "camera_adapter": (["adapters/camera/adapter"], ["rapteam/camera_adapter/"],
                       RUNTIME + ["camera"]),
    "sdv_cli": (["adapters/sdv/cli"], ["rapteam/sdv_cli/"], ["core", "command", "sdv", "web"]),
    "camera_cli": (["adapters/camera/cli"], ["rapteam/camera_cli/"], ["core", "command", "camera"]),
    # The rescue domain: a plain simulator, the team that composes the adapters, its commands.
    "rescue_sim": (["adapters/rescue/src", "adapters/rescue/include/rapteam/rescue"],
                   ["rapteam/rescue/"], ["core"]),
    "rescue_team": (
        ["adapters/rescue/src/team", "adapters/rescue/include/rapteam/rescue_team"],
        ["rapteam/rescue_team/"],
        RUNTIME + ["rescue_sim", "sdv", "camera", "sdv_adapter", "camera_adapter", "web"],
    ),
    "rescue_cli": (
        ["adapters/rescue/cli"],
        ["rapteam/rescue_cli/"],
        RUNTIME + ["command", "rescue_sim", "rescue_team", "sdv", "camera", "sdv_adapter",
                   "camera_adapter", "web"],
    ),
}
# The program may use everything; nothing may use it (it has no headers others could include).
LAYERS["apps"] = (["runtime/apps"], [], [name for name in LAYERS])

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_SUFFIXES = {".cpp", ".hpp", ".h", ".cc"}


def layer_of_path(relative: str):
    """The layer whose source folder is the longest prefix of `relative`, or None."""
    best, best_length = None, -1
    for name, (folders, _, _) in LAYERS.items():
        for folder in folders:
            if (relative == folder or relative.startswith(folder + "/")) and len(folder) > best_length:
                best, best_length = name, len(folder)
    return best


def layer_of_header(header: str):
    for name, (_, prefixes, _) in LAYERS.items():
        for prefix in prefixes:
            if header == prefix or (prefix.endswith("/") and header.startswith(prefix)):
                return name
    return None


def check(root: Path) -> list:
    problems = []
    for name, (folders, _, _) in LAYERS.items():
        for folder in folders:
            base = root / folder
            if not base.is_dir():
                continue
            for path in sorted(base.rglob("*")):
                if path.suffix not in SOURCE_SUFFIXES or not path.is_file():
                    continue
                relative = path.relative_to(root).as_posix()
                own = layer_of_path(relative)
                if own != name:
                    continue  # a deeper folder belongs to another layer; checked there
                allowed = set(LAYERS[own][2]) | {own}
                for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
                    match = INCLUDE.match(line)
                    if not match:
                        continue
                    quote, header = match.groups()
                    if quote == '"':
                        target = (path.parent / header).resolve()
                        try:
                            used = layer_of_path(target.relative_to(root.resolve()).as_posix())
                        except ValueError:
                            used = None
                    else:
                        used = layer_of_header(header)
                    if used is not None and used not in allowed:
                        problems.append(
                            f"{relative}:{number}: layer '{own}' includes {header} of layer "
                            f"'{used}', which it may not use (it may use: "
                            f"{', '.join(sorted(allowed))})")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", type=Path, default=Path(__file__).resolve().parent.parent)
    args = parser.parse_args()
    problems = check(args.root)
    for problem in problems:
        print(problem)
    if problems:
        print(f"check-layers: {len(problems)} include(s) across layers", file=sys.stderr)
        return 1
    print("check-layers: every include respects the layers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
