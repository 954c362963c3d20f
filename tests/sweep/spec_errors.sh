#!/usr/bin/env bash
# A bad spec is refused with its file:line:col before any run starts: exit 2,
# no sweep directory made.
source "$(dirname "$0")/lib.sh"
cd "$SCRATCH"

expect_error() {  # SPEC_FILE EXPECTED_PREFIX EXPECTED_TEXT
    local out rc=0
    out="$("$AQUASIM" sweep "$1" -o "$SCRATCH/out" 2>&1)" || rc=$?
    [ "$rc" = 2 ] || fail "$1: exit $rc, expected 2; said: $out"
    case "$out" in "$2"*) ;; *) fail "$1: expected '$2...', got: $out" ;; esac
    case "$out" in *"$3"*) ;; *) fail "$1: expected '$3' in: $out" ;; esac
    [ ! -e "$SCRATCH/out" ] || fail "$1: the sweep directory was made"
    echo "ok: ${out%%$'\n'*}"
}

printf 'seed = 1\n[options]\nduration = 1\nsped = [0.5]\n[[worlds]]\nname = "a"\n' >unknown.toml
expect_error unknown.toml "unknown.toml:4:1: error: " "unknown option 'sped'"

printf 'seed = 1\n[options]\nduration = 1\ngait = []\n[[worlds]]\nname = "a"\n' >empty.toml
expect_error empty.toml "empty.toml:4:1: error: " "'gait' is an empty list"

printf 'seed = 1\n[options]\nduration = 1\n[[worlds]]\nname = "a"\nterrain = ["%s/slope.gdl",\n  "nothere.gdl"]\n' "$WORLDS" >missing.toml
expect_error missing.toml "missing.toml:7:3: error: " "world file 'nothere.gdl' does not exist"

printf 'seed = 1\n[options]\ngait = ["tripod", "crawl"]\n[[worlds]]\nname = "a"\n' >gait.toml
expect_error gait.toml "gait.toml:3:19: error: " "unknown gait 'crawl'"

printf 'seed = 1\n[options]\nspeed = [0.5, 1.5]\n[[worlds]]\nname = "a"\n' >speed.toml
expect_error speed.toml "speed.toml:3:15: error: " "out of range"

printf 'seed = 1\n[options]\nduration = = 1\n' >syntax.toml
expect_error syntax.toml "syntax.toml:3:12: error: " ""

printf 'seed = 1\n[option]\nduration = 1\n' >table.toml
expect_error table.toml "table.toml:2:2: error: " "unknown key 'option'"

printf '{\n  "seed": 1,\n  "options": {\n    "duration": 1,\n    "turn_rate": [0, 10]\n  },\n  "worlds": [{"name": "a"}]\n}\n' >unknown.json
expect_error unknown.json "unknown.json:5:5: error: " "unknown option 'turn_rate'"

printf '{\n  "seed": 1,\n  "options": {"duration": 1},\n  "worlds": [\n    {"name": "a", "terrain": ["gone.gdl"]}\n  ]\n}\n' >missing.json
expect_error missing.json "missing.json:5:31: error: " "world file 'gone.gdl' does not exist"

printf '{\n  "seed": 1,\n  "options": {"placement": []},\n  "worlds": [{"name": "a"}]\n}\n' >empty.json
expect_error empty.json "empty.json:3:15: error: " "'placement' is an empty list"

echo "PASS: every bad spec refused at its line, nothing run"
