#!/usr/bin/env bash
# The runs behind the results/README.md statements that are not in the study's own outputs: the re-runs of
# quoted designs (simulate), the VAPS readings table, the robustness table, and the designs optimised at the
# loaded lane and at both points. Writes results/claims/*.json (each one `tmdopt simulate` or `tmdopt
# optimize` output, the simulate files without their time histories); scripts/check_readme_numbers.py
# checks the README against them.
#
# Usage: scripts/claims_runs.sh [simulate|optimize|all] [OUT_DIR]   (default: all, results/claims)
# Needs build/bin/tmdopt and results/study/study.json (the designs come from it). About 10 minutes on two
# cores; each run is one process, two at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-all}
out=${2:-results/claims}
bin=build/bin/tmdopt
mkdir -p "$out"

# The Table 3 instance (configs/studies/paper.json: box, start, steps, ε) as a vbtmd spec.
box="case=hongqi,tmds=3,mu_min=0.003,mu_max=0.09,alpha_min=0.6,alpha_max=1.4,zeta_min=0,zeta_max=0.3,mu0=0.03"
design() {  # design LABEL [independent] -> comma-separated full-precision design of that study row
  /usr/bin/python3 - "$1" "${2:-table3}" <<'EOF'
import json, sys
s = json.load(open("results/study/study.json"))
g = next(g for g in s[sys.argv[2]] if g["label"] == sys.argv[1])
print(",".join(repr(v) for v in g["design"]))
EOF
}
tmd_of() {  # tmd_of "mu,alpha,zeta" -> n=3,mu=..,alpha=..,zeta=.. (mu: total of the three)
  IFS=, read -r m a z <<<"$1"
  echo "n=3,mu=$m,alpha=$a,zeta=$z"
}
jobs=()
queue() { jobs+=("$*"); }

if [[ $what == simulate || $what == all ]]; then
  vaps=$(design "VAPS (DH, mu total 0.03)")
  dh=$(design "DH single-variable (3 TMDs)")
  queue "$bin simulate --case hongqi --no-tmd --out $out/simulate_no_tmd.json"
  queue "$bin simulate --case hongqi --tmd $(tmd_of "$vaps") --out $out/simulate_vaps_table3.json"
  queue "$bin simulate --case hongqi --tmd $(tmd_of "$dh") --out $out/simulate_dh_table3.json"
  # The paper's single TMD (μ 0.03, α 1.0237, ζ 0.0401) and its 3-TMD split (each μ 0.01, ζ 0.0401/3).
  queue "$bin simulate --case hongqi --tmd n=1,mu=0.03,alpha=1.0237,zeta=0.0401 --out $out/simulate_paper_1tmd.json"
  queue "$bin simulate --case hongqi --tmd n=3,mu=0.03,alpha=1.0237,zeta=0.0134 --out $out/simulate_paper_3tmd.json"
  for p in lane both_relative; do
    if [[ -f $out/optimize_vaps_$p.json ]]; then
      d=$(/usr/bin/python3 -c "import json,sys; print(','.join(repr(v) for v in json.load(open(sys.argv[1]))['best_x']))" \
        "$out/optimize_vaps_$p.json")
      queue "$bin simulate --case hongqi --tmd $(tmd_of "$d") --out $out/simulate_vaps_$p.json"
    fi
  done
fi

if [[ $what == optimize || $what == all ]]; then
  # The Table 3 VAPS run at the loaded lane, and at the worse of the two points, each against its own
  # no-TMD peak.
  queue "$bin optimize --problem 'vbtmd:$box,point=mid_main_span_lane' --optimizer 'vaps' --budget 600 --cache --out $out/optimize_vaps_lane.json"
  # The lane's peak is the larger one for every design, so max() in mm is the lane's optimum; each point
  # measured against its own no-TMD peak (objective=mix, weight 1: D_z / D_max) balances the two.
  queue "$bin optimize --problem 'vbtmd:$box,point=max(mid_main_span;mid_main_span_lane)' --optimizer 'vaps' --budget 600 --cache --out $out/optimize_vaps_both.json"
  queue "$bin optimize --problem 'vbtmd:$box,objective=mix,weight=1,point=max(mid_main_span;mid_main_span_lane)' --optimizer 'vaps' --budget 600 --cache --out $out/optimize_vaps_both_relative.json"
  # The 9-variable VAPS design and Table 3's VAPS design on road samples and speeds they were not
  # optimised for: one evaluation each (the start).
  nine=$(design "VAPS (DH, mu total 0.03)" independent)
  three=$(design "VAPS (DH, mu total 0.03)")
  for c in seeds=[1] seeds=[2] seeds=[3] seeds=[4] seeds=[5] speeds_kmh=[40] speeds_kmh=[45] speeds_kmh=[55] \
    speeds_kmh=[60] speeds_kmh=[90] speeds_kmh=[100]; do
    tag=$(echo "$c" | tr -d '[]' | tr = _)
    queue "$bin optimize --problem 'vbtmd:$box,layout=independent,$c' --optimizer 'ps' --budget 1 --start $nine --out $out/robust_9var_$tag.json --no-trace"
    queue "$bin optimize --problem 'vbtmd:$box,$c' --optimizer 'ps' --budget 1 --start $three --out $out/robust_3var_$tag.json --no-trace"
  done
  # VAPS against PS under other readings and settings (same problem, start and budget as Table 3).
  steps="[0.1;0.05;0.1]"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'ps:step=$steps,eps=0.001' --budget 600 --cache --out $out/readings_ps.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'ps:step=$steps,eps=0.001,shrink=0.25' --budget 600 --cache --out $out/readings_ps_shrink0.25.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001' --budget 600 --cache --out $out/readings_vaps.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001,beta=0.25' --budget 600 --cache --out $out/readings_vaps_beta0.25.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001,lambda=1.05' --budget 600 --cache --out $out/readings_vaps_lambda1.05.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001,lambda=1.05,beta=0.25' --budget 600 --cache --out $out/readings_vaps_lambda1.05_beta0.25.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001,delta_max=2' --budget 600 --cache --out $out/readings_vaps_deltamax2.json"
  queue "$bin optimize --problem 'vbtmd:$box' --optimizer 'vaps:eta=$steps,eps=0.001,step_basis=sum' --budget 600 --cache --out $out/readings_vaps_step_sum.json"
fi

# Outputs that exist are kept (a re-run fills in what is missing; delete a file to redo it).
todo=()
for j in "${jobs[@]}"; do
  f=${j##*--out }
  f=${f%% *}
  [[ -n ${SKIP:-} && $f == *"$SKIP"* ]] && continue  # e.g. an output another invocation is writing
  [[ -e $f ]] || todo+=("$j")
done
jobs=("${todo[@]}")

# One command a line; xargs -d '\n' leaves the quotes to sh.
printf '%s\n' "${jobs[@]}" | xargs -d '\n' -P 2 -I{} sh -c '{} > /dev/null'
echo "claims_runs: wrote $(ls "$out" | wc -l) files in $out"
# The simulate outputs without their time histories (5 MB a file; the README quotes peaks and rates).
shopt -s nullglob
sims=("$out"/simulate_*.json)
if ((${#sims[@]})); then /usr/bin/python3 scripts/strip_histories.py "${sims[@]}"; fi
