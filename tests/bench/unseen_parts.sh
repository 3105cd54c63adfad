#!/usr/bin/env bash
# Meshes parts nobody tuned plaster for, at their default size: the CAD demos shipped with gmsh
# (gmsh-doc: every .geo and STEP file, tessellated by gmsh into STL), gmsh-doc's own STL files (its
# API demos, tutorial 13's part, the stl_to_cartesian converter's lever), OpenCASCADE's sample STLs
# and its sample CAD files (BREP, STEP, IGES: chairs, cookers, nuts, screws, a crank arm…,
# tessellated by gmsh the same way), small machined parts drawn for it in cad_parts/ (brackets,
# blocks and a disc with holes, chamfers and fillets from 0.3 to 3; a gear blank, a pipe tee, an
# open box, a hex nut, a stepped shaft, a ring with a post, bosses; a knife blade, a pointed rod,
# a heat sink, a cup, a connecting rod, a dome shell, a plate with pin holes… — tessellated the same way),
# and scan-like organic solids (organic_parts.py: dense
# marching-cubes surfaces of noisy smooth shapes, one of genus 2). Prints one line per part: exit code, then hexes, layers,
# min scaled Jacobian and the most its sharp features and narrow corners allow (the report's ceiling), mean scaled
# Jacobian, mean corner κ, boundary distance / diagonal, volume error and seconds from the report
# (or the message for a refused input), and at the end how many parts reach each of issue 6's
# goals. Not a test: most demos are open surfaces or assemblies of solids
# sharing faces, which plaster refuses with exit 2, and that is the point of running them too.
#   tests/bench/unseen_parts.sh [BUILD_DIR] [WORK_DIR]
set -uo pipefail
build=${1:-build}
work=${2:-$(mktemp -d)}
plaster=$(cd "$build" && pwd)/bin/plaster
here=$(cd "$(dirname "$0")" && pwd)
gmsh_doc=/usr/share/doc/gmsh-doc
demos=$gmsh_doc/doc/gmsh/demos/boolean
occ=/usr/share/opencascade/data/stl
occ_cad=/usr/share/opencascade/data
mkdir -p "$work"
cd "$work" || exit 1
# Tessellates a CAD file into an STL with gmsh (arguments: the file, options, -o OUT). Up to 3
# tries: gmsh crashes on some files only now and then (OpenCASCADE's MODERN_Table_1.brep: a
# segfault in 2 of 6 runs), which made the part set differ between runs. In a subshell that
# does not exec gmsh, so that a crash leaves no job message.
tessellate() {
  for _ in 1 2 3; do
    (timeout 120 gmsh -2 "$@" -format stl -v 0; exit $?) > /dev/null 2>&1 && return 0
  done
  return 1
}
# The .geo demos import the STEP files next to them, so all are copied (unzipped) here first.
cp "$demos"/*.geo .
for f in "$demos"/*.gz; do zcat "$f" > "$(basename "${f%.gz}")"; done
for src in *.geo *.step *.stp; do
  [ -e "$src" ] && tessellate "$src" -o "${src%.*}.stl"
done
# A part drawn at several edge sizes lists them in a line "// edge: …" (its parameter `edge`).
for f in "$here"/cad_parts/*.geo; do
  name=cad_$(basename "${f%.geo}")
  edges=$(sed -n 's|^// edge: ||p' "$f")
  if [ -z "$edges" ]; then
    tessellate "$f" -o "$name.stl"
  fi
  for e in $edges; do
    tessellate "$f" -setnumber edge "$e" -o "${name}_$e.stl"
  done
done
for f in "$gmsh_doc"/doc/gmsh/demos/*/*.stl.gz "$gmsh_doc"/doc/gmsh/tutorial/*.stl.gz "$gmsh_doc"/converters/*/*.stl.gz; do
  [ -e "$f" ] && zcat "$f" > "gmsh_$(basename "${f%.gz}")"
done
for f in "$occ"/*.stl; do [ -e "$f" ] && cp "$f" "occ_$(basename "$f")"; done
for f in "$occ_cad"/occ/*.brep "$occ_cad"/step/*.step "$occ_cad"/iges/*.iges; do
  [ -e "$f" ] && tessellate "$f" -o "occ_$(basename "${f%.*}")_${f##*.}.stl"
done
/usr/bin/python3 "$here/organic_parts.py" . || echo "organic_parts.py failed (needs python3-vtk9)"
printf '%-28s %4s %8s %6s %7s %7s %7s %7s %9s %8s %7s\n' part exit hexes layers min_sj ceiling mean_sj kappa dist/diag vol_err seconds
meshed=()  # reports of the parts meshed in this run
for stl in *.stl; do
  name=${stl%.stl}
  start=$(date +%s.%N)
  timeout 900 "$plaster" mesh "$stl" -o "$name.vtu" --report "$name.json" -q 2> "$name.err"
  code=$?
  seconds=$(echo "$(date +%s.%N) - $start" | bc)
  if [ $code = 0 ]; then
    meshed+=("$name.json")
    python3 - "$name" "$code" "$seconds" <<'EOF'
import json, sys
name, code, seconds = sys.argv[1], sys.argv[2], float(sys.argv[3])
r = json.load(open(name + '.json'))
c = r['check']
print(f"{name:<28} {code:>4} {r['hexes']:>8} {r['front']['layers']:>6} {r['min_scaled_jacobian']:>7.3f} "
      f"{r['surface']['scaled_jacobian_ceiling']:>7.3f} {r['mean_scaled_jacobian']:>7.3f} {r['mean_corner_condition']:>7.3f} {c['boundary_distance_over_diagonal']:>9.4f} "
      f"{c['volume_error']:>8.4f} {seconds:>7.1f}")
EOF
  else
    printf '%-28s %4s %s\n' "$name" "$code" "$(tail -1 "$name.err" | cut -c1-150)"
  fi
  rm -f "$name.vtu"
done
# Against issue 6's goals: how many of the meshed parts reach each (the minimum to the 3rd digit).
python3 - "${meshed[@]}" <<'EOF'
import json, sys
reports = [json.load(open(f)) for f in sys.argv[1:]]
def count(test): return sum(1 for r in reports if test(r))
def above_ceiling(r): return r['min_scaled_jacobian'] > r['surface']['scaled_jacobian_ceiling'] + 1e-9
allowed = [r for r in reports if r['surface']['scaled_jacobian_ceiling'] >= 0.3]
print(f"{len(reports)} meshed: min SJ >= 0.3 on {count(lambda r: round(r['min_scaled_jacobian'], 3) >= 0.3)} "
      f"(of the {len(allowed)} whose features allow it; above that ceiling on "
      f"{count(above_ceiling)}), "
      f"mean SJ >= 0.75 on {count(lambda r: r['mean_scaled_jacobian'] >= 0.75)}, "
      f"mean corner kappa <= 3.5 on {count(lambda r: r['mean_corner_condition'] <= 3.5)}, "
      f"boundary <= 0.5% of the diagonal on {count(lambda r: r['check']['boundary_distance_over_diagonal'] <= 0.005)}, "
      f"volume within 1% on {count(lambda r: abs(r['check']['volume_error']) <= 0.01)}; "
      f"{sum(r['seconds']['total'] for r in reports):.0f} s in all")
# A mesh above its ceiling shows the ceiling is no bound there: name them.
for f, r in zip(sys.argv[1:], reports):
  if above_ceiling(r):
    print(f"above its ceiling: {f[:-len('.json')]} ({r['min_scaled_jacobian']:.3f} > {r['surface']['scaled_jacobian_ceiling']:.3f})")
EOF
