"""What a row of runs.csv depends on besides its key. A sweep folder remembers it (sweep_settings.json), and a
restart with other settings is refused: its rows would be reused for runs they are not."""
import hashlib
import json
import os


class SettingsMismatch(Exception):
    pass


def _sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_settings(spec):
    return {
        "scenario": spec.scenario,
        "scenario_sha256": _sha256(spec.scenario),
        "after_push_s": spec.after_push_s,
        "settle_window_s": spec.settle_window_s,
        "period_s": spec.period_s,
        "variants": [{"name": v.name, "hierarchy": v.hierarchy,
                      "hierarchy_sha256": _sha256(v.hierarchy) if v.hierarchy else None,
                      "sets": [list(s) for s in v.sets],
                      "perturbs": [list(p) for p in v.perturbs]} for v in spec.variants],
    }


def check_or_write(out_dir, spec):
    path = os.path.join(out_dir, "sweep_settings.json")
    mine = run_settings(spec)
    if os.path.exists(path):
        with open(path) as f:
            theirs = json.load(f)
        # A variant stored before perturbations were part of its definition had none.
        stored = {v["name"]: {"perturbs": [], **v} for v in theirs.get("variants", [])}
        for v in mine["variants"]:
            if v["name"] in stored and stored[v["name"]] != v:
                raise SettingsMismatch(f"{path}: variant '{v['name']}' was defined otherwise when these runs "
                                       "were made; use another --out (or rename the variant)")
        for key in ("scenario", "scenario_sha256", "after_push_s", "settle_window_s", "period_s"):
            if theirs.get(key) != mine[key]:
                raise SettingsMismatch(f"{path}: '{key}' was {theirs.get(key)!r} for the runs in this folder, "
                                       f"now {mine[key]!r}; use another --out")
        names = {v["name"] for v in mine["variants"]}
        mine["variants"] += [v for n, v in stored.items() if n not in names]
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        json.dump(mine, f, indent=1)
    os.replace(tmp, path)
