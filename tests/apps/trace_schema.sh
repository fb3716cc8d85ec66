#!/usr/bin/env bash
# The trace's viewer records (docs/trace.md, schema 2): the start record names the schema, the
# scene follows it, poses come every pose period with three numbers per robot and four per
# block, every robot's goal tree and plan stages are recorded, and agent models for small teams.
set -eu
bin=$1 dir=$2
rm -rf "$dir" && mkdir -p "$dir"
"$bin" run --max-turns 300 --fail b1@120 --trace "$dir/t.jsonl" >/dev/null || true
/usr/bin/python3 - "$dir/t.jsonl" <<'PY'
import json, sys
recs = [json.loads(l) for l in open(sys.argv[1])]
def need(ok, what):
    if not ok:
        sys.exit("trace schema: " + what)
need(recs[0]["type"] == "start" and recs[0]["schema"] == 2, "line 1 is the start record, schema 2")
need(recs[1]["type"] == "scene", "line 2 is the scene record")
scene = recs[1]
robots, blocks = len(scene["robots"]), len(scene["blocks"])
need((robots, blocks) == (6, 7), f"the default scene has 6 robots and 7 blocks, not {robots}, {blocks}")
poses = [r for r in recs if r["type"] == "poses"]
need([p["turn"] for p in poses] == list(range(0, 301, scene["pose_period"])),
     "poses at turns 0, 5, ..., 300: " + str([p["turn"] for p in poses][:5]))
need(all(len(p["robots"]) == 3 * robots and len(p["blocks"]) == 4 * blocks for p in poses),
     "three numbers per robot and four per block in every poses record")
goals = [r for r in recs if r["type"] == "goal"]
need({g["robot"] for g in goals} == {r["name"] for r in scene["robots"]}, "every robot's goal tree")
need(all("goal" in g and "params" in g for g in goals if g["turn"] == 0), "new goals carry label and params")
need({"Active", "Achieved"} <= {g["state"] for g in goals}, "goal states change")
need(any(r["type"] == "stage" and r["stage"] for r in recs), "plan stages")
need(all(r["by"] for r in recs if r["type"] == "task_state" and r["to"] in ("OthersInexec", "OthersAuctioned")),
     "OthersInexec and OthersAuctioned name the robot")
agents = [r for r in recs if r["type"] == "agents"]
need(sorted({a["turn"] for a in agents}) == [0, 50, 100, 150, 200, 250, 300], "agent models every 50 turns")
need(not any(a["robot"] == "b1" and a["turn"] > 120 for a in agents), "no agent models from a failed robot")
need("obstacles" not in scene, "the default scene has no obstacles key")
print(f"ok: {len(recs)} records, {len(poses)} poses, {len(goals)} goal changes")
PY
# A generated scenario with three obstacles: the scene lists them as four numbers each, inside
# the arena, as the environment file gives them.
"$bin" scenario --robots 6 --obstacles 3 --seed 2 --out "$dir/gen" >/dev/null
"$bin" run --env "$dir/gen/environment.xml" --agents "$dir/gen/agents.xml" --max-turns 5 \
  --trace "$dir/o.jsonl" >/dev/null || true
/usr/bin/python3 - "$dir/o.jsonl" "$dir/gen/environment.xml" <<'PY'
import json, sys, xml.etree.ElementTree as ET
scene = [json.loads(l) for l in open(sys.argv[1])][1]
boxes = [[float(o.get(k)) for k in ("x", "y", "width", "height")] for o in ET.parse(sys.argv[2]).iter("obstacle")]
want = [[x, y, x + w, y + h] for x, y, w, h in boxes]
if len(want) != 3 or scene.get("obstacles") != want:
    sys.exit(f"trace schema: the scene's obstacles {scene.get('obstacles')} are not the file's {want}")
print("ok: 3 obstacles in the scene")
PY
