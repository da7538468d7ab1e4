#!/usr/bin/env python3
"""The include graph of src/ and cli/, as a newcomer would want it (issue 9):

- every include of a stage's header comes from that stage or one it links (the stages and
  their links are read from src/CMakeLists.txt, so this says in words what the build
  enforces by include roots);
- no two files include each other, directly or round a longer loop;
- each heavy dependency is behind one door: CGAL in src/cgal/cgal.cpp, tinygltf in the
  glTF writer and reader, OpenImageIO in the image module, CLI11 in cli/main.cpp.
Prints one line per finding and exits 1 if there is any."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".")
DOORS = {
    "CGAL/": {"src/cgal/cgal.cpp"},
    "tiny_gltf.h": {"src/export/gltf_writer.cpp", "src/export/gltf_reader.cpp"},
    "OpenImageIO/": {"src/imaging/oiio_module.cpp"},
    "CLI/": {"cli/main.cpp"},
}


def stages():
    """{stage: set of stages it links directly}, from the orchid_stage() calls."""
    text = (root / "src/CMakeLists.txt").read_text()
    links = {}
    for call in re.finditer(r"^orchid_stage\((\w+)(.*?)\)", text, re.S | re.M):
        body = call.group(2)
        deps = body.split("DEPENDS", 1)[1].split() if "DEPENDS" in body else []
        links[call.group(1)] = set(deps)
    return links


def below(links):
    """{stage: every stage it may include}, the transitive closure of its links."""
    seen = {}

    def visit(s):
        if s not in seen:
            seen[s] = {s}
            for d in links.get(s, ()):
                seen[s] |= visit(d)
        return seen[s]

    for s in links:
        visit(s)
    return seen


def sources():
    for folder in ("src", "cli"):
        for p in sorted((root / folder).rglob("*")):
            if p.suffix in (".h", ".cpp"):
                yield p.relative_to(root).as_posix()


def main():
    findings = []
    links = stages()
    allowed = below(links)
    graph = {}
    for path in sources():
        text = (root / path).read_text()
        graph[path] = []
        stage = path.split("/")[1] if path.startswith("src/") else "cli"
        for line_no, line in enumerate(text.splitlines(), 1):
            m = re.match(r'\s*#\s*include\s*"([^"]+)"', line)
            if m and "/" in m.group(1):
                target = m.group(1)
                to_stage = target.split("/")[0]
                if to_stage in links and stage != "cli" and to_stage not in allowed.get(stage, {stage}):
                    findings.append(f"{path}:{line_no}: stage '{stage}' includes '{target}' of stage "
                                    f"'{to_stage}', which it does not link")
                graph[path].append("src/" + target)
            m = re.match(r'\s*#\s*include\s*[<"]([^>"]+)[>"]', line)  # "tiny_gltf.h" is a door too
            if m:
                for prefix, doors in DOORS.items():
                    if m.group(1).startswith(prefix) and path not in doors:
                        findings.append(f"{path}:{line_no}: includes {m.group(1)}, which only "
                                        f"{' and '.join(sorted(doors))} may")
    # Cycles: a depth-first walk that meets a file still on its path.
    state = {}

    def walk(f, path):
        state[f] = "open"
        for g in graph.get(f, ()):
            if state.get(g) == "open":
                findings.append("include cycle: " + " -> ".join(path[path.index(g):] + [g]))
            elif g in graph and g not in state:
                walk(g, path + [g])
        state[f] = "done"

    for f in graph:
        if f not in state:
            walk(f, [f])
    for f in findings:
        print(f)
    print(f"{len(graph)} files, {len(links)} stages: {len(findings)} finding(s)")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
