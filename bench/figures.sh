#!/usr/bin/env bash
# The tables of docs/performance.md, each printed as Markdown by running the benchmarks
# and harnesses it names:
#
#   bash bench/figures.sh targets            # the figures against their targets
#   bash bench/figures.sh stages [RUNS]      # a run's stages, natively (CLI) and in wasm (Node)
#   bash bench/figures.sh scaling [RUNS]     # the stages against the mesh, natively and in wasm
#   bash bench/figures.sh parts              # Criterion: the aerodynamic parts by mesh
#   bash bench/figures.sh structural [STEPS] # a structural change, natively and in wasm
#   bash bench/figures.sh studies            # parameter studies, natively and in Chromium
#   bash bench/figures.sh first-load [RUNS]  # bytes and time to the first graph, 3 networks
#   bash bench/figures.sh sizes              # the files a first load fetches, raw and gzipped
#   bash bench/figures.sh criterion [BENCH…] # every Criterion median of benches/ (default: all)
#
# Needs the release binary (cargo build --release; BEMROM=path overrides) and, for the
# wasm and page figures, pkg/ (bash scripts/build-pkg.sh), Node, and Chromium with
# playwright-core (tests/e2e).
# Each table ends with the load average at its end: on a shared machine medians move by
# ±20 %, so compare figures measured at one moment.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${CARGO_TARGET_DIR:-target}
bin=${BEMROM:-$target/release/bemrom}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

need_bin() {
  [ -x "$bin" ] || { echo "no $bin: cargo build --release first" >&2; exit 1; }
}
load() {
  echo
  echo "_$(date -u +%Y-%m-%d), load average $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores._"
}
# Milliseconds in a readable unit (node's, so that every table rounds alike).
fmt_js='const fmt = (ms) => ms >= 1000 ? `${(ms / 1000).toFixed(2)} s` : ms >= 100 ? `${ms.toFixed(0)} ms`
  : ms >= 10 ? `${ms.toFixed(1)} ms` : ms >= 1 ? `${ms.toFixed(2)} ms` : `${(ms * 1000).toFixed(0)} µs`;'

# Criterion medians of the benches named (benches/*.rs), in a table of every benchmark
# they ran. CRITERION_HOME keeps this run's estimates apart from any other's.
criterion_json() {
  export CRITERION_HOME="$tmp/criterion"
  local args=()
  for b in "$@"; do args+=(--bench "$b"); done
  cargo bench --quiet "${args[@]}" -- "${FILTER[@]}" >&2
  node -e '
    const fs = require("fs"), path = require("path");
    const out = [];
    const walk = (d) => { for (const e of fs.readdirSync(d, { withFileTypes: true })) {
      const p = path.join(d, e.name);
      if (!e.isDirectory()) continue;
      if (e.name === "new" && fs.existsSync(path.join(p, "estimates.json"))) {
        const id = JSON.parse(fs.readFileSync(path.join(p, "benchmark.json"))).full_id;
        const m = JSON.parse(fs.readFileSync(path.join(p, "estimates.json"))).median;
        out.push({ id, median: m.point_estimate / 1e6, lo: m.confidence_interval.lower_bound / 1e6,
          hi: m.confidence_interval.upper_bound / 1e6 });
      } else if (e.name !== "report" && e.name !== "base" && e.name !== "change") walk(p);
    } };
    walk(process.argv[1]);
    console.log(JSON.stringify(out));
  ' "$CRITERION_HOME"
}

table_criterion() {
  local benches=("$@")
  [ ${#benches[@]} -gt 0 ] || benches=(steady aero sweep)
  FILTER=()
  criterion_json "${benches[@]}" > "$tmp/c.json"
  node -e "$fmt_js"'
    const rows = JSON.parse(require("fs").readFileSync(process.argv[1]));
    console.log("| benchmark | median | 95 % interval of the median |");
    console.log("|---|---|---|");
    for (const r of rows) console.log(`| \`${r.id}\` | ${fmt(r.median)} | ${fmt(r.lo)} – ${fmt(r.hi)} |`);
  ' "$tmp/c.json"
  load
}

# The CLI's stage timings (a process a run, as a user runs it), medians of RUNS runs, and
# the wasm build's under Node (bench/stages.mjs), for four cases.
table_stages() {
  need_bin
  local runs=${1:-11}
  local big=$(( runs / 4 > 3 ? runs / 4 : 3 ))
  local -A flags=([default]="" [wb]="--body-diameter-ratio 0.4" [paper]="--mesh paper"
    [a]="--mesh paper --aspect-ratio 7 --body-diameter-ratio 0.4")
  for c in default wb paper a; do
    local n=$runs
    [ "$c" = default ] || [ "$c" = wb ] || n=$big
    for ((i = 0; i < n; i++)); do
      # shellcheck disable=SC2086
      "$bin" flutter ${flags[$c]} --format json > "$tmp/native-$c-$i.json" 2> /dev/null
    done
  done
  node bench/stages.mjs "$runs" > "$tmp/wasm.jsonl"
  node -e "$fmt_js"'
    const fs = require("fs"), dir = process.argv[1];
    const median = (xs) => { const s = [...xs].sort((x, y) => x - y), m = s.length >> 1;
      return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]); };
    const names = { default: "default (auto 32 × 10)", wb: "wing-body D/c 0.4", paper: "paper\u2019s mesh 16 × 50",
      a: "case A: AR 7 wing-body, 16 × 50" };
    const wasm = Object.fromEntries(fs.readFileSync(`${dir}/wasm.jsonl`, "utf8").trim().split("\n")
      .map((l) => JSON.parse(l)).map((r) => [r.case, r]));
    const stages = ["mesh", "influence", "factorise", "eigenanalysis", "rom", "structure", "coupling", "sweep"];
    console.log(`| case | ${stages.join(" | ")} | whole run |`);
    console.log(`|---|${stages.map(() => "---|").join("")}---|`);
    for (const c of Object.keys(names)) {
      const runs = fs.readdirSync(dir).filter((f) => f.startsWith(`native-${c}-`))
        .map((f) => Object.fromEntries(JSON.parse(fs.readFileSync(`${dir}/${f}`)).timings));
      const nat = (k) => median(runs.map((t) => t[k] ?? 0));
      const w = wasm[c];
      console.log(`| ${names[c]}, native (${runs.length} runs) | ${stages.map((k) => fmt(nat(k))).join(" | ")} | ${fmt(nat("total"))} |`);
      console.log(`| ${names[c]}, wasm (${w.runs} runs) | ${stages.map((k) => fmt(w.stages[k] ?? 0)).join(" | ")} | ${fmt(w.wall)} (×${(w.wall / nat("total")).toFixed(1)}) |`);
    }
  ' "$tmp"
  load
}

# The figures the speed targets are set for: Criterion's default analysis, the wasm
# build's in Node, the page's in headless Chromium (the e2e tests print them).
table_targets() {
  need_bin
  FILTER=('^aero/flutter_default/wing_alone$')
  criterion_json aero > "$tmp/c.json"
  node bench/stages.mjs 11 default paper > "$tmp/wasm.jsonl"
  node bench/wasm-structural.mjs 21 > "$tmp/structural.txt"
  node tests/e2e/page.test.mjs "$bin" > "$tmp/page.txt"
  node tests/e2e/study.test.mjs "$bin" > "$tmp/study.txt"
  node -e "$fmt_js"'
    const fs = require("fs"), dir = process.argv[1];
    const read = (f) => fs.readFileSync(`${dir}/${f}`, "utf8");
    const grab = (text, re) => { const m = text.match(re); if (!m) throw new Error(`not found: ${re}`); return Number(m[1]); };
    const crit = JSON.parse(read("c.json")).find((r) => r.id === "aero/flutter_default/wing_alone");
    const wasm = Object.fromEntries(read("wasm.jsonl").trim().split("\n").map((l) => JSON.parse(l)).map((r) => [r.case, r]));
    const page = read("page.txt"), study = read("study.txt");
    const rows = [
      ["default analysis, native (Criterion `aero/flutter_default/wing_alone`)", "< 40 ms", fmt(crit.median)],
      ["default analysis, Node over pkg/ (`bench/stages.mjs`, median of 11)", "< 100 ms", fmt(wasm.default.wall)],
      ["default analysis, click to drawn graphs, Chromium (`tests/e2e/page.test.mjs`)", "< 150 ms",
        fmt(grab(page, /U_F = \S+ \((\d+) ms click to graph/))],
      ["the main worker’s warm-up as the page opens, Chromium", "–", fmt(grab(page, /after the (\d+) ms warm-up/))],
      ["a structural change, key to drawn graphs, Chromium (median of 8 steps)", "< 20 ms",
        fmt(grab(page, /live input, 8 steps.*drawn (\d+)/))],
      ["a structural change, Node (`bench/wasm-structural.mjs`)", "–", fmt(grab(read("structural.txt"), /median ([\d.]+) ms/))],
      ["20-point aspect-ratio study, Chromium, 2 workers (`tests/e2e/study.test.mjs`)", "< 3 s",
        fmt(grab(study, /20-point aspect-ratio study: (\d+) ms/))],
      ["40-point mass-ratio study, Chromium", "< 0.5 s", fmt(grab(study, /40-point mass-ratio study: (\d+) ms/))],
      ["the paper\u2019s mesh in wasm, Node (median of 3)", "< 0.7 s", fmt(wasm.paper.wall)],
    ];
    console.log("| figure | target | measured |");
    console.log("|---|---|---|");
    for (const r of rows) console.log(`| ${r.join(" | ")} |`);
  ' "$tmp"
  load
}

# `bemrom study` natively (both cores) against the page's pool of workers (the e2e).
table_studies() {
  need_bin
  local -a specs=(
    "--param aspect_ratio --values 0.5:7:20"
    "--param aspect_ratio --values 0.5:7:20 --series body_diameter_ratio=0,0.4"
    "--param mass_ratio --values 5:45:40"
  )
  : > "$tmp/native.txt"
  for s in "${specs[@]}"; do
    local t0 t1
    t0=$(date +%s%N)
    # shellcheck disable=SC2086
    "$bin" study $s --format json > /dev/null
    t1=$(date +%s%N)
    echo $(( (t1 - t0) / 1000000 )) >> "$tmp/native.txt"
  done
  node tests/e2e/study.test.mjs "$bin" > "$tmp/study.txt"
  node -e "$fmt_js"'
    const fs = require("fs"), dir = process.argv[1];
    const native = fs.readFileSync(`${dir}/native.txt`, "utf8").trim().split("\n").map(Number);
    const study = fs.readFileSync(`${dir}/study.txt`, "utf8");
    const grab = (re) => Number(study.match(re)[1]);
    const rows = [
      ["U_F against aspect_ratio 0.5–7, 20 points, wing alone", native[0], grab(/20-point aspect-ratio study: (\d+) ms/)],
      ["the paper\u2019s conclusion: the same with D/c 0 and 0.4, 40 points", native[1], grab(/the paper.s conclusion \(2 × 20 points.*\): (\d+) ms/)],
      ["U_F against mass_ratio 5–45, 40 points (all but each worker\u2019s first keep the ROM)", native[2], grab(/40-point mass-ratio study: (\d+) ms/)],
    ];
    const workers = study.match(/on (\d+) workers/)[1];
    console.log(`| study | native (\`bemrom study\`, ${require("os").cpus().length} threads) | headless Chromium (${workers} workers) |`);
    console.log("|---|---|---|");
    for (const [name, n, c] of rows) console.log(`| ${name} | ${fmt(n)} | ${fmt(c)} |`);
  ' "$tmp"
  load
}

# The CLI's stages against the mesh (the default wing on custom meshes), medians of RUNS
# runs, with the wasm build's whole run under Node (bench/stages.mjs) beside them.
table_scaling() {
  need_bin
  local runs=${1:-5}
  local meshes=(16x10 32x10 16x24 32x24 16x50 32x50)
  for m in "${meshes[@]}"; do
    for ((i = 0; i < runs; i++)); do
      # (stderr: the warning that a mesh is coarser than the auto one, known here)
      "$bin" flutter --mesh custom --mesh-chordwise "${m%x*}" --mesh-spanwise "${m#*x}" --format json \
        > "$tmp/native-$m-$i.json" 2> /dev/null
    done
  done
  node bench/stages.mjs "$runs" "${meshes[@]}" > "$tmp/wasm.jsonl"
  node -e "$fmt_js"'
    const fs = require("fs"), dir = process.argv[1], meshes = process.argv.slice(2);
    const median = (xs) => { const s = [...xs].sort((x, y) => x - y), m = s.length >> 1;
      return s.length % 2 ? s[m] : 0.5 * (s[m - 1] + s[m]); };
    const wasm = Object.fromEntries(fs.readFileSync(`${dir}/wasm.jsonl`, "utf8").trim().split("\n")
      .map((l) => JSON.parse(l)).map((r) => [r.case, r]));
    const stages = ["influence", "factorise", "eigenanalysis", "rom", "sweep"];
    const n = fs.readdirSync(dir).filter((f) => f.startsWith(`native-${meshes[0]}-`)).length;
    console.log(`| mesh | n_B | n_W | ${stages.join(" | ")} | whole run, native (${n} runs) | whole run, wasm |`);
    console.log(`|---|---|---|${stages.map(() => "---|").join("")}---|---|`);
    for (const m of meshes) {
      const reports = fs.readdirSync(dir).filter((f) => f.startsWith(`native-${m}-`))
        .map((f) => JSON.parse(fs.readFileSync(`${dir}/${f}`)));
      const t = reports.map((r) => Object.fromEntries(r.timings));
      const nat = (k) => median(t.map((x) => x[k] ?? 0));
      const { body, wake } = reports[0].mesh;
      const w = wasm[m];
      console.log(`| ${m.replace("x", " × ")} | ${body} | ${wake} | ${stages.map((k) => fmt(nat(k))).join(" | ")} | ${fmt(nat("total"))} | ${fmt(w.wall)} (${w.runs} runs) |`);
    }
  ' "$tmp" "${meshes[@]}"
  load
}

# Criterion medians of the aerodynamic parts (benches/steady.rs, benches/aero.rs) on the
# three meshes they run: the coarse 16 × 10, the default wing's auto 32 × 10, the paper's.
table_parts() {
  FILTER=('^(steady/|aero/(wake_pencil|eigenmodes|build_to_rom))')
  criterion_json steady aero > "$tmp/c.json"
  node -e "$fmt_js"'
    const rows = JSON.parse(require("fs").readFileSync(process.argv[1]));
    const meshes = ["16x10", "32x10", "16x50"];
    const names = [
      ["steady/assemble", "influence matrices, with the z-symmetry (as run)"],
      ["steady/assemble_full", "influence matrices, every coefficient"],
      ["steady/factorise+solve", "steady LU with the Kutta capacitance, two solves"],
      ["aero/wake_pencil", "the wake pencil H, F_r"],
      ["aero/eigenmodes", "the wake\u2019s eigenmodes, as run"],
      ["aero/eigenmodes_without_outer_path", "the same without the outer path (dense; Arnoldi for 16 × 50)"],
      ["aero/build_to_rom", "everything up to the ROM"],
    ];
    const at = (id, m) => rows.find((r) => r.id === `${id}/${m}`);
    console.log(`| part (Criterion) | ${meshes.map((m) => m.replace("x", " × ")).join(" | ")} |`);
    console.log(`|---|${meshes.map(() => "---|").join("")}`);
    for (const [id, name] of names) {
      const cells = meshes.map((m) => { const r = at(id, m); return r ? fmt(r.median) : "–"; });
      console.log(`| ${name} (\`${id}\`) | ${cells.join(" | ")} |`);
    }
  ' "$tmp/c.json"
  load
}

# A structural change with the aerodynamic ROM kept: Criterion's benches/sweep.rs natively,
# bench/wasm-structural.mjs (the model handle in wasm, STEPS steps) under Node.
table_structural() {
  local steps=${1:-21}
  FILTER=('^structural/')
  criterion_json sweep > "$tmp/c.json"
  node bench/wasm-structural.mjs "$steps" > "$tmp/structural.txt"
  node -e "$fmt_js"'
    const fs = require("fs");
    const rows = JSON.parse(fs.readFileSync(process.argv[1]));
    const text = fs.readFileSync(process.argv[2], "utf8");
    const grab = (re) => { const m = text.match(re); if (!m) throw new Error(`not found: ${re}`); return Number(m[1]); };
    const nat = (id) => fmt(rows.find((r) => r.id === `structural/${id}`).median);
    const [structure, coupling, sweep] = ["structure", "coupling", "sweep"].map((s) => grab(new RegExp(`${s} ([\\d.]+)`)));
    const table = [
      ["the beam\u2019s modes", "beam_modes", fmt(structure) + " (stage `structure`)"],
      ["the update: beam, coupling, state space", "update", fmt(structure + coupling) + " (`structure` + `coupling`)"],
      ["the sweep: 50 speeds and the crossing", "sweep", fmt(sweep) + " (stage `sweep`)"],
      ["a structural change: the update and the sweep", "update_and_sweep", fmt(grab(/median ([\d.]+) ms/)) + " (`analyze`, whole)"],
      ["one root\u2019s branches at U = 2.5 (the mode view\u2019s question)", "branch_roots", fmt(grab(/a root at U = 2.5: ([\d.]+) ms/)) + " (`root`, with its mode)"],
    ];
    console.log("| what | native (Criterion `structural/…`) | wasm, Node (`bench/wasm-structural.mjs`) |");
    console.log("|---|---|---|");
    for (const [name, id, w] of table) console.log(`| ${name} | ${nat(id)} (\`${id}\`) | ${w} |`);
  ' "$tmp/c.json" "$tmp/structural.txt"
  load
}

# The bytes a first load fetches: the files as served, and gzipped at the best level
# (what `bemrom serve` sends to a client that accepts gzip).
table_sizes() {
  local www=(www/*.js www/*.html www/*.css)
  local f r g raw=0 gz=0
  echo "| file | bytes | gzipped |"
  echo "|---|---|---|"
  for f in pkg/bemrom_bg.wasm pkg/bemrom.js pkg/schema.json "${www[@]}"; do
    r=$(wc -c < "$f")
    g=$(gzip -9 -c "$f" | wc -c)
    case "$f" in
      pkg/*) printf '| `%s` | %d kB | %d kB |\n' "$f" $(((r + 512) / 1024)) $(((g + 512) / 1024)) ;;
      *) raw=$((raw + r)) gz=$((gz + g)) ;;
    esac
  done
  printf '| `www/`: %d files of script, markup and style | %d kB | %d kB |\n' "${#www[@]}" \
    $(((raw + 512) / 1024)) $(((gz + 512) / 1024))
  echo
  echo "_$(date -u +%Y-%m-%d), pkg/ of commit $(git log -1 --format=%h -- pkg/bemrom_bg.wasm)._"
}

# bench/first-load.mjs on loopback, at 20 and at 4 Mbit/s.
table_first_load() {
  need_bin
  local runs=${1:-5}
  for rate in "" 20 4; do
    # shellcheck disable=SC2086
    node bench/first-load.mjs "$bin" . "$runs" $rate >> "$tmp/load.txt"
  done
  node -e '
    const lines = require("fs").readFileSync(process.argv[1], "utf8").trim().split("\n");
    console.log("| page, network | bytes, cold | first graph, cold | first graph, warm | the form appears (cold) | bytes, warm |");
    console.log("|---|---|---|---|---|---|");
    for (const l of lines) {
      const m = l.match(/^(\w+)(?: at (\d+) Mbit\/s)?: cold (\d+) kB in [\d.]+ requests, (\d+) ms \(min \d+\)(?: \(the form at (\d+) ms[^)]*\))?; warm (\d+) kB in [\d.]+ requests, (\d+) ms/);
      if (!m) throw new Error(`unexpected line: ${l}`);
      const [, page, rate, cold, coldMs, form, warm, warmMs] = m;
      const s = (ms) => `${(ms / 1000).toFixed(1)} s`;
      console.log(`| ${page === "embed" ? "example page `embed.html`" : page}, ${rate ? `${rate} Mbit/s` : "loopback"} | ${cold} kB | ${s(coldMs)} | ${s(warmMs)} | ${form ? s(form) : "–"} | ${warm} kB |`);
    }
  ' "$tmp/load.txt"
  load
}

case "${1:-}" in
  targets) table_targets ;;
  stages) shift; table_stages "$@" ;;
  scaling) shift; table_scaling "$@" ;;
  parts) table_parts ;;
  structural) shift; table_structural "$@" ;;
  criterion) shift; table_criterion "$@" ;;
  studies) table_studies ;;
  sizes) table_sizes ;;
  first-load) shift; table_first_load "$@" ;;
  *) sed -n '2,19p' "$0" >&2; exit 2 ;;
esac
