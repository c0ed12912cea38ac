#!/usr/bin/env bash
# A newcomer's first hour, as CI runs it: hydro installed with `cargo install
# --locked --path .` into a temporary root, then, from an empty folder and
# with nothing of the repository at hand, every shipped example written with
# `hydro example NAME --write vessels`, and every `hydro` command of the
# README's and docs/'s shell blocks run there, each exiting as the page says
# (0, or 1 where its comment says "exit status 1").
#
#   bash scripts/newcomer.sh
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The repository's own build folder, so that the install reuses its release build.
cargo install --locked --quiet --path "$repo" --root "$tmp/root" --target-dir "$repo/target"
export PATH="$tmp/root/bin:$PATH"
export HOME="$tmp/home"
mkdir -p "$tmp/work" "$HOME"
cd "$tmp/work"
hydro --version
for name in $(hydro example --list | awk '{print $1}'); do
  hydro example "$name" --write vessels > /dev/null
done
echo "examples written: $(find vessels -type f | wc -l) files"
python3 - "$repo" <<'EOF'
import pathlib, re, subprocess, sys
repo = pathlib.Path(sys.argv[1])
pages = [repo / "README.md"] + sorted((repo / "docs").glob("*.md"))
ran = failed = 0
for page in pages:
    block, pending = False, ""
    for line in page.read_text().splitlines():
        if line.startswith("```"):
            block = line.strip() == "```sh"
            continue
        if not block:
            continue
        if line.endswith("\\"):
            pending += line[:-1]
            continue
        line, pending = pending + line, ""
        command, _, comment = line.partition(" # ")
        command = command.strip()
        if not (command.startswith("hydro ") or (command.startswith("cat ") and "| hydro " in command)):
            continue
        if " > " in command:
            target = pathlib.Path(command.split(" > ", 1)[1].strip().replace("~", str(pathlib.Path.home())))
            target.parent.mkdir(parents=True, exist_ok=True)
        expected = 1 if "exit status 1" in comment else 0
        done = subprocess.run(["bash", "-o", "pipefail", "-c", command], capture_output=True, text=True)
        ran += 1
        if done.returncode != expected:
            failed += 1
            print(f"{page.name}: `{command}` exited {done.returncode}, expected {expected}: {done.stderr.strip()[:300]}")
print(f"newcomer: {ran} commands of the README and docs/ run where a user is, {failed} failed")
sys.exit(1 if failed or ran < 40 else 0)
EOF
