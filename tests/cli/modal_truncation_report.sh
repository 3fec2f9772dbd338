# The truncation check of a modal plant in a study's results (issue 24):
# results.json "plant_truncation" (against its schema) and the report's
# "Modal truncation" table and warnings, for a 6-DOF grounded chain (numpy:
# its modes, the static flexibility G = K^-1 and each channel's captured
# share S_ii / G_ii of 2 retained modes, the reference):
#  - 2 modes with `static:` and `residual: false`, harmonics at 1.5 and 3.5 Hz
#    (3.5 Hz is 0.57 of the highest retained mode): both warnings, the
#    shares numpy gives;
#  - 2 modes with the residual (`static:`) and the 1.5 Hz harmonic only: the
#    residual applied, no warning.
set -eu
PATH=/usr/bin:$PATH  # Debian's python3, with python3-numpy
R=${RIDEQ:-build/rideq}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
python3 - "$T" <<'PY'
import numpy as np, sys, json
d = sys.argv[1]
m = np.array([12.0, 8.0, 10.0, 6.0, 9.0, 5.0])
k = np.array([4.0e4, 2.5e4, 3.0e4, 1.8e4, 2.2e4, 1.5e4])
n = 6
K = np.zeros((n, n)); K[0, 0] = k[0]
for i in range(1, n):
    K[i - 1, i - 1] += k[i]; K[i, i] += k[i]; K[i - 1, i] -= k[i]; K[i, i - 1] -= k[i]
Mh = np.diag(1 / np.sqrt(m))
w2, U = np.linalg.eigh(Mh @ K @ Mh)
Phi = Mh @ U
G = np.linalg.inv(K)
keep = [0, 1]
S = (Phi[:, keep] / w2[keep]) @ Phi[:, keep].T
share = np.diag(S) / np.diag(G)
names = ["x1", "x2", "x3", "x4", "x5", "S1.z"]
with open(f"{d}/shapes.csv", "w") as f:
    for row in Phi[:, keep]: f.write(", ".join(repr(float(v)) for v in row) + "\n")
with open(f"{d}/static.csv", "w") as f:
    for row in G: f.write(", ".join(repr(float(v)) for v in row) + "\n")
fr = ", ".join(repr(float(np.sqrt(x) / (2 * np.pi))) for x in w2[keep])
for tag, extra in (("u", "    residual: false\n"), ("c", "")):
    open(f"{d}/{tag}.yaml", "w").write(f"""rideq: 1
kind: plant
source:
  modal:
    frequencies: [{fr}]
    damping: 0.02
    shapes: shapes.csv
    static: static.csv
{extra}inputs: [{", ".join(names)}]
""")
json.dump({"share": dict(zip(names, share.tolist())), "top": float(np.sqrt(w2[1]) / (2 * np.pi))},
          open(f"{d}/ref.json", "w"))
PY
cat >"$T/seats.yaml" <<EOF
rideq: 1
kind: seatmap
seat: {use: $(pwd)/examples/seats/paper-seat.yaml, floor: floor, surface: surface}
rating: {node: surface, axes: [z]}
seats:
  - {name: S1, role: crew, floor: S1}
EOF
printf 'rideq: 1\nkind: loads\nharmonics:\n  - {frequency: 1.5, forces: {x1: 100}}\n  - {frequency: 3.5, forces: {x1: 80, x3: 40}}\n' >"$T/loads_u.yaml"
printf 'rideq: 1\nkind: loads\nharmonics:\n  - {frequency: 1.5, forces: {x1: 100}}\n' >"$T/loads_c.yaml"
for tag in u c; do
  printf 'rideq: 1\nkind: study\nplant: %s.yaml\nloads: loads_%s.yaml\nseatmap: seats.yaml\nconfigurations:\n  baseline: {}\nbaseline: baseline\n' \
    "$tag" "$tag" >"$T/study_$tag.yaml"
  "$R" run "$T/study_$tag.yaml" -o "$T/out_$tag" 2>"$T/$tag.err" >/dev/null || { cat "$T/$tag.err"; fail "run $tag"; }
done
python3 - "$T" <<'PY'
import json, sys, re, html
import jsonschema
d = sys.argv[1]
ref = json.load(open(f"{d}/ref.json"))
schema = json.load(open("schemas/results.output.schema.json"))
for tag in ("u", "c"):
    res = json.load(open(f"{d}/out_{tag}/results.json"))
    jsonschema.validate(res, schema)
    t = res["plant_truncation"]
    assert t["modes"] == 2 and abs(t["highest_mode_hz"] - ref["top"]) < 1e-12 * ref["top"], t
    assert t["residual"] == (tag == "c"), t
    assert t["highest_harmonic_hz"] == (3.5 if tag == "u" else 1.5), t
    for c, s in ref["share"].items():
        assert abs(t["static_share"][c] - s) < 1e-12, (tag, c, t["static_share"][c], s)
    want = ["harmonics", "static_share"] if tag == "u" else []
    assert t["warnings"] == want, (tag, t["warnings"])
    page = html.unescape(open(f"{d}/out_{tag}/report.html").read())
    assert "Modal truncation" in page, tag
    low = min(ref["share"], key=ref["share"].get)
    nlow = sum(s < 0.9 for s in ref["share"].values())
    w_share = (f"the retained modes capture only {100 * ref['share'][low]:.3g} % of the static flexibility at channel "
               f"{low} ({nlow} of 6 channels below 90 %), and no residual is applied")
    w_freq = "the harmonics go up to 3.5 Hz, 0.57 of the highest retained mode"
    assert (w_share in page) == (tag == "u") and (w_freq in page) == (tag == "u"), (tag, w_share)
    for c, s in ref["share"].items():   # one table row per channel with its share
        assert re.search(r"<td>%s</td>\s*<td class=\"n\">%.4g %%</td>" % (re.escape(c), 100 * s), page), (tag, c)
print("truncation check in results.json and the report: shares agree with numpy, warnings as expected")
PY
echo "modal_truncation_report: ok"
