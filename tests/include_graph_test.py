#!/usr/bin/env python3
"""The include graph of src/ and cli/, as a newcomer would want it (issue 9):

- every include of a stage's header comes from that stage or one it links (the stages and
  their links are read from src/CMakeLists.txt, so this says in words what the build
  enforces by include roots);
- no two files include each other, directly or round a longer loop;
- each heavy dependency is behind one door: CGAL in src/cgal/cgal.cpp, tinygltf in the
  glTF writer and reader, OpenImageIO in the image module, CLI11 in cli/main.cpp, pugixml
  in src/document/svg_tree.cpp;
- input files have one door too (issue 10, DESIGN.md section 5): only src/base/input_file.cpp
  opens files to read them (regular files only, never blocking, size-checked, names inside
  an input kept in its folder), so that every reader added later (SVG, textures, gallery
  manifests) gets the same rules. The few files that open other things say why below;
  tinygltf and OpenImageIO are handed callbacks and bytes, never a path to open.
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
    "pugixml": {"src/document/svg_tree.cpp"},
}

# What opens a file, a folder or a process's output: POSIX, C and C++ streams, and the
# tinygltf and OpenImageIO calls that would open a path themselves.
OPENERS = re.compile(
    r"::open\s*\(|\bopen(at2?|dir)\s*\(|\bfdopendir\s*\(|\bf?reopen\s*\(|\bfopen\s*\(|\bpopen\s*\("
    r"|\b(i|o)?fstream\b|\bFILE\s*\*|directory_iterator|LoadASCIIFromFile|LoadBinaryFromFile"
    r"|tinygltf::ReadWholeFile|ImageInput::open|ImageBuf\s+\w+\s*\(\s*\w")
OPENER_DOORS = {
    "src/base/input_file.cpp": "the one door for input files",
    "src/export/output_file.cpp": "outputs, staged and renamed into place",
    "src/render/child_process.cpp": "the child's log and /dev/null",
    "src/render/temp_dir.cpp": "its own temporary folder",
    "src/base/cleanup.cpp": "the folders it empties on a signal, registered by orchidc itself",
    "src/render/povray.cpp": "the scene it writes and the PNG POV-Ray renders, in its own temporary folder",
    "cli/compare.cpp": "the difference image it staged itself",
    "src/imaging/oiio_module.cpp": "OpenImageIO, reading the bytes it is handed (an IOMemReader proxy)",
}


def opener_findings(path, text):
    """Lines of `path` that open a file though it is not one of OPENER_DOORS."""
    if path in OPENER_DOORS:
        return []
    found = []
    for line_no, line in enumerate(text.splitlines(), 1):
        if OPENERS.search(line.split("//")[0]):
            found.append(f"{path}:{line_no}: opens a file; read inputs through src/base/input_file.h "
                         f"(read_input_file, read_inner_file): {line.strip()[:80]}")
    return found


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
        findings += opener_findings(path, text)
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
