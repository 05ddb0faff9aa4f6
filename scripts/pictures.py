#!/usr/bin/python3
"""The pictures in docs/img, each drawn by a command from committed data (docs/img/pictures.tsv).

  scripts/pictures.py draw [--build DIR] [NAME...]   redraw (all, or the named pictures), stamp each
  scripts/pictures.py check [--build DIR]            every picture listed, stamped, and stamped with
                                                     the hash of the data committed now

A picture is stamped with a PNG tEXt chunk, keyword "grainpack-data": the sha256 over its data
files (each file's path, a NUL, its bytes, in sorted path order) and the list of those files. A
picture drawn from other data than what is committed, or left behind when its data changed, fails
`check` naming the picture and the files. Where a picture's data are made by the code (the demo's
bed curves: the command's {data} folder), `check --build` also remakes them into a scratch folder
and compares them with the committed ones number by number (relative 1e-9), so that a picture of
the demo cannot stay behind a change of the demo.

Manifest lines (tab-separated): NAME.png, data files (space-separated; globs allowed), command.
In a command {out} is the picture to write, {build} the build folder, {data} the folder its data
go to (docs/img/data/NAME when drawing), {tmp} a scratch folder.
"""
import glob
import hashlib
import os
import struct
import subprocess
import sys
import tempfile
import zlib

ROOT = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))
IMG = os.path.join(ROOT, "docs", "img")
MANIFEST = os.path.join(IMG, "pictures.tsv")
KEYWORD = b"grainpack-data"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class PictureError(Exception):
    pass


def read_manifest():
    entries = []
    with open(MANIFEST) as f:
        for lineno, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            cols = line.split("\t")
            if len(cols) != 3 or not cols[0].endswith(".png"):
                raise PictureError(f"{MANIFEST}:{lineno}: want 'NAME.png<TAB>DATA FILES<TAB>COMMAND', got {line!r}")
            entries.append({"name": cols[0], "data": cols[1].split(), "command": cols[2], "line": lineno})
    return entries


def data_dir(entry):
    return os.path.join("docs", "img", "data", entry["name"][:-4])


def data_files(entry):
    files = set()
    for pattern in entry["data"]:
        pattern = pattern.replace("{data}", data_dir(entry))
        hits = glob.glob(os.path.join(ROOT, pattern))
        if not hits:
            raise PictureError(f"{MANIFEST}:{entry['line']}: {entry['name']}: no file matches its data {pattern!r}")
        files.update(os.path.relpath(h, ROOT) for h in hits)
    return sorted(files)


def data_hash(files):
    h = hashlib.sha256()
    for rel in files:
        h.update(rel.encode() + b"\0")
        with open(os.path.join(ROOT, rel), "rb") as f:
            h.update(f.read())
    return h.hexdigest()


def png_chunks(blob, path):
    if not blob.startswith(PNG_SIGNATURE):
        raise PictureError(f"{path}: not a PNG file")
    pos, chunks = len(PNG_SIGNATURE), []
    while pos < len(blob):
        if pos + 8 > len(blob):
            raise PictureError(f"{path}: truncated PNG chunk at byte {pos}")
        length, kind = struct.unpack(">I4s", blob[pos:pos + 8])
        chunks.append((kind, blob[pos + 8:pos + 8 + length]))
        pos += 12 + length
    return chunks


def png_write(path, chunks):
    out = [PNG_SIGNATURE]
    for kind, body in chunks:
        out.append(struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))
    with open(path, "wb") as f:
        f.write(b"".join(out))


def stamp(path, files):
    """Replace the picture's grainpack-data chunk by the hash and list of FILES."""
    with open(path, "rb") as f:
        chunks = png_chunks(f.read(), path)
    chunks = [c for c in chunks if not (c[0] == b"tEXt" and c[1].startswith(KEYWORD + b"\0"))]
    text = KEYWORD + b"\0" + f"sha256={data_hash(files)} files={' '.join(files)}".encode("latin-1")
    chunks.insert(1, (b"tEXt", text))  # after IHDR
    png_write(path, chunks)


def stamped_hash(path):
    with open(path, "rb") as f:
        for kind, body in png_chunks(f.read(), path):
            if kind == b"tEXt" and body.startswith(KEYWORD + b"\0"):
                value = body[len(KEYWORD) + 1:].decode("latin-1")
                return value.split()[0].removeprefix("sha256=")
    return None


def run_command(entry, out, build, data, tmp):
    command = entry["command"].format(out=out, build=build, data=data, tmp=tmp)
    if "{data}" in entry["command"]:
        os.makedirs(os.path.join(ROOT, data), exist_ok=True)
    done = subprocess.run(command, shell=True, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        raise PictureError(f"{entry['name']}: its command failed ({done.returncode}): {command}\n{done.stderr[-2000:]}")


def draw(entries, build):
    for entry in entries:
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(IMG, entry["name"])
            run_command(entry, out, build, data_dir(entry), tmp)
        files = data_files(entry)
        stamp(out, files)
        print(f"drew {entry['name']} from {len(files)} files")


def numbers_match(committed, remade):
    a, b = committed.replace(",", " ").split(), remade.replace(",", " ").split()
    if len(a) != len(b):
        return f"{len(a)} fields committed, {len(b)} remade"
    for k, (x, y) in enumerate(zip(a, b)):
        if x == y:
            continue
        try:
            fx, fy = float(x), float(y)
        except ValueError:
            return f"field {k + 1}: {x!r} committed, {y!r} remade"
        if abs(fx - fy) > 1e-9 * max(abs(fx), abs(fy), 1e-300):
            return f"field {k + 1}: {x} committed, {y} remade"
    return None


def check_entry(entry, build):
    """The problems of one picture: unstamped, stamped from other data, or (with a build) data
    the current code no longer makes."""
    path = os.path.join(IMG, entry["name"])
    rel = os.path.relpath(path, ROOT)
    if not os.path.exists(path):
        return [f"{rel}: listed but missing"]
    try:
        files = data_files(entry)
        have, want = stamped_hash(path), data_hash(files)
    except (PictureError, OSError) as e:
        return [str(e)]
    if have is None:
        return [f"{rel}: carries no {KEYWORD.decode()} stamp: draw it with scripts/pictures.py draw {entry['name']}"]
    if have != want:
        return [f"{rel}: drawn from other data than the committed {' '.join(files)} "
                f"(stamp {have[:12]}, data {want[:12]}): redraw it with scripts/pictures.py draw {entry['name']}"]
    if not build or "{data}" not in entry["command"]:
        return []
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        try:
            run_command(entry, os.path.join(tmp, "picture.png"), build, os.path.relpath(os.path.join(tmp, "data"), ROOT), tmp)
        except PictureError as e:
            return [str(e)]
        for f in files:
            remade = os.path.join(tmp, "data", os.path.basename(f))
            if not os.path.exists(remade):
                problems.append(f"{f}: the command of {rel} no longer makes it")
                continue
            why = numbers_match(open(os.path.join(ROOT, f)).read(), open(remade).read())
            if why:
                problems.append(f"{f}: not what the current code makes ({why}): redraw {entry['name']}")
    return problems


def check(entries, build):
    failed = 0
    listed = {e["name"] for e in entries}
    for png in sorted(glob.glob(os.path.join(IMG, "*.png"))):
        if os.path.basename(png) not in listed:
            print(f"FAIL: {os.path.relpath(png, ROOT)}: not in {os.path.relpath(MANIFEST, ROOT)} (no command draws it)")
            failed += 1
    for entry in entries:
        problems = check_entry(entry, build)
        for p in problems:
            print("FAIL:", p)
        if not problems:
            print(f"ok: docs/img/{entry['name']}")
        failed += bool(problems)
    return 1 if failed else 0


def main(argv):
    if len(argv) < 2 or argv[1] not in ("draw", "check"):
        print(__doc__)
        return 2
    build = os.path.join(ROOT, "build")
    args = argv[2:]
    if len(args) >= 2 and args[0] == "--build":
        build, args = os.path.realpath(args[1]), args[2:]
    try:
        entries = read_manifest()
        if argv[1] == "check":
            return check(entries, build if "--build" in argv else None)
        chosen = [e for e in entries if not args or e["name"] in args or e["name"][:-4] in args]
        unknown = set(args) - {e["name"] for e in entries} - {e["name"][:-4] for e in entries}
        if unknown:
            raise PictureError(f"no picture named {', '.join(sorted(unknown))} in {MANIFEST}")
        draw(chosen, build)
        return 0
    except PictureError as e:
        print("error:", e, file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
