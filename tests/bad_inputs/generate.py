#!/usr/bin/env python3
"""Writes the bad-input catalogue (tests/bad_inputs/<reader>/...). Run from anywhere:
   python3 tests/bad_inputs/generate.py
The files are committed; this script documents how each was made and rebuilds them.
Checkpoints (checkpoint/*.bin) are cut from a real one: pass --checkpoint FILE (a
checkpoint.bin written by `bulkshift pour`)."""
import json, os, shutil, struct, sys

HERE = os.path.dirname(os.path.abspath(__file__))


def w(rel, text, binary=False):
    p = os.path.join(HERE, rel)
    os.makedirs(os.path.dirname(p), exist_ok=True)
    with open(p, "wb" if binary else "w") as f:
        f.write(text)


def j(rel, obj):
    w(rel, json.dumps(obj, indent=1) + "\n")


# ---- a tiny valid pour case, edited per entry ----------------------------------------
def case(**edits):
    c = {
        "schema": "bulkshift.case/1",
        "particles": {"size": {"d_min_m": 0.0027, "d_max_m": 0.0033}},
        "container": {"type": "box", "width_m": 0.03, "height_m": 0.04},
        "fill": {"height_m": 0.012, "seed": 3},
        "output": {"frames": 2},
    }
    for k, v in edits.items():
        if v is None:
            c.pop(k, None)
        else:
            c[k] = v
    return c


# ---- material (collide --material FILE) -----------------------------------------------
j("material/wrong_type_density.json", {"density_kg_m3": "heavy"})
j("material/negative_density.json", {"density_kg_m3": -1310})
j("material/nan_string_restitution.json", {"restitution": "NaN"})
w("material/huge_exponent_modulus.json", '{"youngs_modulus_pa": 1e999}\n')
w("material/negative_huge_exponent.json", '{"friction": -1e999}\n')
j("material/poisson_half.json", {"poisson_ratio": 0.5})
j("material/not_an_object.json", [1, 2])
w("material/empty.json", "")
j("material/dynamic_above_static.json", {"friction_static": 0.3, "friction_dynamic": 0.6})
j("material/unknown_key.json", {"frictoin": 0.3})
w("material/truncated.json", '{"name": "sand", "density_kg_m3": 16')
w("material/invalid_utf8.json", b'{"name": "\xff\xfe sand"}\n', binary=True)
w("material/deep_nesting.json", "[" * 100000 + "]" * 100000 + "\n")

# ---- pour case (pour FILE --out DIR) --------------------------------------------------
j("case/missing_fill.json", case(fill=None))
j("case/wrong_type_fill_height.json", case(fill={"height_m": "high"}))
j("case/negative_diameter.json", case(particles={"size": {"d_min_m": -0.003, "d_max_m": 0.0033}}))
j("case/zero_particles.json", case(fill={"mass_kg": 1e-9}))
j("case/fill_mass_1e12_particles.json",
  case(container={"type": "box", "width_m": 1e4, "height_m": 1e4}, fill={"mass_kg": 1e10}))
j("case/huge_box_fill_height.json",
  case(container={"type": "box", "width_m": 1e5, "height_m": 1e5}, fill={"height_m": 1e5}))
j("case/polygon_self_intersecting.json",
  case(container={"type": "polygon", "walls": [
      {"name": "bowtie", "points_m": [[0, 0], [0.03, 0.04], [0.03, 0], [0, 0.04]], "closed": True}]}))
j("case/polygon_open_interior.json",
  case(container={"type": "polygon", "walls": [{"points_m": [[0, 0.04], [0, 0], [0.03, 0], [0.03, 0.04]]}],
                  "interior_m": [[0, 0], [0.03, 0]]}))
j("case/polygon_bowtie_interior.json",
  case(container={"type": "polygon", "walls": [{"points_m": [[0, 0.04], [0, 0], [0.03, 0], [0.03, 0.04]]}],
                  "interior_m": [[0, 0], [0.03, 0.04], [0.03, 0], [0, 0.04]]}))
j("case/particles_larger_than_hold.json", case(particles={"size": {"d_min_m": 0.05, "d_max_m": 0.06}}))
j("case/time_step_above_stability.json", case(solver={"time_step_s": 0.01}))
j("case/gravity_zero.json", case(gravity_m_s2=[0, 0]))
j("case/gravity_nan_string.json", case(gravity_m_s2=["NaN", -9.81]))
w("case/gravity_huge_exponent.json", json.dumps(case(), indent=1).replace('"output"', '"gravity_m_s2": [0, -1e999],\n "output"'))
j("case/threads_zero.json", case(solver={"threads": 0}))
j("case/seed_fraction.json", case(fill={"height_m": 0.012, "seed": 2.5}))
w("case/duplicate_key.json", '{"fill": {"height_m": 0.012, "height_m": 0.013},\n "container": {"type": "box", "width_m": 0.03, "height_m": 0.04}}\n')
j("case/missing_material_file.json", case(material="no-such-material.json"))
j("case/material_is_folder.json", case(material="."))
j("case/not_an_object.json", "just a string")
j("case/discrete_empty.json", case(particles={"size": {"distribution": "discrete", "diameters_m": []}}))
j("case/fractions_not_one.json",
  case(particles={"size": {"distribution": "discrete", "diameters_m": [0.003, 0.004], "fractions": [0.5, 0.6]}}))
j("case/frames_negative.json", case(output={"frames": -1}))
j("case/fill_above_container.json", case(fill={"height_m": 0.5}))
j("case/polygon_point_nan_string.json",
  case(container={"type": "polygon", "walls": [{"points_m": [[0, 0.04], [0, "NaN"], [0.03, 0], [0.03, 0.04]]}]}))
w("case/deep_nesting_in_field.json", '{"fill": ' + "[" * 100000 + "]" * 100000 + "}\n")
w("case/deep_nesting_objects.json", '{"a":' * 50000 + "1" + "}" * 50000 + "\n")
w("case/trailing_comma.json", '{"fill": {"height_m": 0.012,}}\n')
w("case/nul_bytes.json", b'{"fill": \x00\x00}\n', binary=True)
j("case/viscous_gamma_s_above_step_limit.json",
  case(material={"youngs_modulus_pa": 1e6, "friction": 0.5, "gamma_s": 1e3}, contact={"tangential": "viscous", "rolling": "none"}))
j("case/tiny.json", case())  # valid: the base of the --set entries

# ---- tilt case (tilt FILE --out DIR) --------------------------------------------------
def tilt(t, **edits):
    c = case(container={"type": "tilting_box", "length_m": 0.03, "height_m": 0.012},
             fill={"height_m": 0.012, "seed": 1}, output=None)
    c["tilt"] = t
    c.update(edits)
    return c

j("tilt/max_angle_95.json", tilt({"max_angle_deg": 95}))
j("tilt/seeds_zero.json", tilt({"seeds": 0}))
j("tilt/seeds_1e9.json", tilt({"seeds": 1e9}))
j("tilt/rate_wrong_type.json", tilt({"rate_deg_per_s": "fast"}))
j("tilt/not_an_object.json", tilt([1, 2, 3]))
j("tilt/seeds_negative_in_list.json", tilt({"seeds": [1, -2]}))
j("tilt/seeds_twice.json", tilt({"seeds": [1, 2, 1]}))
j("tilt/vtk_frames_huge.json", tilt({"output": {"vtk_frames": 1e12}}))
w("tilt/rate_huge_exponent.json", json.dumps(tilt({"rate_deg_per_s": 1})).replace('"rate_deg_per_s": 1', '"rate_deg_per_s": 1e400'))
j("tilt/step_above_max.json", tilt({"protocol": "step", "step_deg": 60}))

# ---- vessel (hydrostatics FILE --out DIR) ---------------------------------------------
def vessel(**edits):
    v = {
        "name": "tiny barge", "length_m": 2.0, "water_density_kg_per_m3": 1000.0,
        "hull": {"kind": "box", "beam_m": 0.34, "depth_m": 0.30, "draft_m": 0.11},
        "hull_mass_kg": 37.4, "hull_kg_m": 0.159, "hull_radius_of_gyration_m": 0.1102,
        "holds": [{"name": "hold", "points_m": [[-0.17, 0.0], [0.17, 0.0], [0.17, 0.30], [-0.17, 0.30]], "length_m": 2.0}],
    }
    for k, val in edits.items():
        if val is None:
            v.pop(k, None)
        else:
            v[k] = val
    return v

j("vessel/hold_self_intersecting.json",
  vessel(holds=[{"name": "bowtie", "points_m": [[-0.1, 0.0], [0.1, 0.2], [0.1, 0.0], [-0.1, 0.2]], "length_m": 2.0}]))
j("vessel/hold_open_two_points.json", vessel(holds=[{"name": "line", "points_m": [[-0.1, 0.0], [0.1, 0.0]], "length_m": 2.0}]))
j("vessel/negative_beam.json", vessel(hull={"kind": "box", "beam_m": -0.34, "depth_m": 0.30, "draft_m": 0.11}))
j("vessel/draft_above_depth.json", vessel(hull={"kind": "box", "beam_m": 0.34, "depth_m": 0.30, "draft_m": 0.5}))
j("vessel/missing_hull.json", vessel(hull=None))
j("vessel/nan_string_length.json", vessel(length_m="NaN"))
j("vessel/unknown_hull_kind.json", vessel(hull={"kind": "catamaran", "beam_m": 0.34, "depth_m": 0.30, "draft_m": 0.11}))
j("vessel/hold_outside_hull.json",
  vessel(kg_m=0.11, holds=[{"name": "outside", "points_m": [[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]], "length_m": 2.0}]))
w("vessel/huge_exponent_mass.json", json.dumps(vessel()).replace('"hull_mass_kg": 37.4', '"hull_mass_kg": 1e999'))
w("vessel/deep_nesting.json", '{"holds": ' + "[" * 100000 + "]" * 100000 + "}\n")

# ---- roll case (roll FILE --out DIR); vessel.json beside it ---------------------------
j("roll/vessel.json", vessel(roll={"added_inertia_kg_m2": 0.38, "damping_ratio": 0.02, "wave_slope_coefficient": 1.0},
                             downflooding_points=[{"name": "deck edge", "point_m": [-0.17, 0.30]}]))
def roll(**edits):
    r = {
        "schema": "bulkshift.roll/1", "vessel": "vessel.json", "cargo": {"mode": "frozen"},
        "material": {"youngs_modulus_pa": 1e6, "restitution": 0.5, "friction": 0.5},
        "particles": {"size": {"d_min_m": 0.0045, "d_max_m": 0.0055}},
        "fill": {"height_m": 0.03, "seed": 2},
        "wave": {"omega_rad_per_s": 4.0, "amplitude_m": 0.01},
        "roll": {"duration_s": 1.0},
    }
    for k, val in edits.items():
        if val is None:
            r.pop(k, None)
        else:
            r[k] = val
    return r

j("roll/missing_vessel_file.json", roll(vessel="no-such-vessel.json"))
j("roll/negative_omega.json", roll(wave={"omega_rad_per_s": -4.0, "amplitude_m": 0.01}))
j("roll/duration_1e12.json", roll(roll={"duration_s": 1e12}))
j("roll/sample_interval_zero.json", roll(roll={"duration_s": 1.0, "sample_interval_s": 0}))
j("roll/flow_shift_negative.json", roll(cargo={"mode": "granular"}, roll={"duration_s": 1.0, "flow_shift_diameters": -0.1}))
j("roll/prescribed_frozen_cargo.json", roll(roll={"duration_s": 1.0, "prescribed": {"amplitude_deg": 20}}))
j("roll/prescribed_amplitude_95.json", roll(cargo={"mode": "granular"}, roll={"duration_s": 1.0, "prescribed": {"amplitude_deg": 95}}))
j("roll/prescribed_growth_past_90.json",
  roll(cargo={"mode": "granular"}, roll={"duration_s": 50.0, "prescribed": {"amplitude_deg": 40, "growth_deg_per_period": 10}}))
j("roll/prescribed_with_initial_heel.json",
  roll(cargo={"mode": "granular"}, roll={"duration_s": 1.0, "initial_heel_deg": 5, "prescribed": {"amplitude_deg": 20}}))
j("roll/particles_larger_than_hold.json",
  roll(cargo={"mode": "granular"}, particles={"size": {"d_min_m": 0.5, "d_max_m": 0.6}}))
j("roll/time_step_above_stability.json", roll(cargo={"mode": "granular"}, solver={"time_step_s": 0.05}))
j("roll/unknown_hold.json", roll(hold="no such hold"))
j("roll/sample_interval_tiny.json", roll(roll={"duration_s": 50, "sample_interval_s": 1e-9}))
j("roll/time_step_tiny.json", roll(roll={"duration_s": 50.0, "time_step_s": 1e-15}))
j("roll/critical_duration_1e12.json",
  roll(roll={"duration_s": 1.0}, margins={"critical_amplitude": {"enabled": True, "duration_s": 1e12}}))
j("roll/critical_duration_many_samples.json",
  roll(roll={"duration_s": 1.0, "sample_interval_s": 0.001}, margins={"critical_amplitude": {"enabled": True, "duration_s": 1e5}}))
w("roll/deep_nesting.json", '{"wave": ' + "{" * 300 + "}" * 300 + "}\n")
j("roll/granular_fill_mass_huge.json", roll(cargo={"mode": "granular"}, fill={"mass_kg": 1e9}))

# ---- loading condition (assess FILE --out DIR) ----------------------------------------
with open(os.path.join(HERE, "..", "..", "examples", "conditions", "default.json")) as f:
    base_condition = json.load(f)
base_condition["ship"]["vessel"] = "../../../examples/vessels/handysize-bulk-carrier.json"
# Paths in the example are relative to examples/conditions/; the entries live in
# tests/bad_inputs/condition/, so each declared tilt case is re-pointed there.
for hold in base_condition.get("holds", []):
    dem = hold.get("cargo", {}).get("dem", {})
    if "tilt_case" in dem:
        dem["tilt_case"] = os.path.relpath(
            os.path.normpath(os.path.join(HERE, "..", "..", "examples", "conditions", dem["tilt_case"])),
            os.path.join(HERE, "condition"))

def condition(edit):
    c = json.loads(json.dumps(base_condition))
    edit(c)
    return c

j("condition/missing_ship.json", condition(lambda c: c.pop("ship")))
j("condition/negative_mass.json", condition(lambda c: c["loading"]["masses"][0].__setitem__("mass_t", -42000)))
j("condition/missing_vessel_file.json", condition(lambda c: c["ship"].__setitem__("vessel", "no-such-vessel.json")))
j("condition/fill_mass_huge.json", condition(lambda c: c["holds"][0]["fill"].__setitem__("mass_t", 1e12)))
j("condition/wrong_type_holds.json", condition(lambda c: c.__setitem__("holds", "hold 3")))
j("condition/unknown_vessel_hold.json", condition(lambda c: c["holds"][0].__setitem__("vessel_hold", "hold 99")))
j("condition/nan_string_kg.json", condition(lambda c: c["loading"]["masses"][1].__setitem__("kg_m", "NaN")))
j("condition/bad_date.json", condition(lambda c: c.__setitem__("date", "2025-13-45")))

# ---- bench bed (bench --bed FILE): "[box] xlo xhi ylo yhi", then "id x y radius" -------
bed_head = "0 0.1 0 0.1\n1 0.01 0.01 0.0015\n"
w("bench/duplicate_centre.txt", bed_head + "2 0.02 0.01 0.0015\n3 0.01 0.01 0.0015\n")
w("bench/garbage_line.txt", bed_head + "2 0.02 oops 0.0015\n")
w("bench/negative_radius.txt", bed_head + "2 0.02 0.01 -0.0015\n")
w("bench/outside_box.txt", bed_head + "2 0.2 0.01 0.0015\n")
w("bench/no_particles.txt", "0 0.1 0 0.1\n\n# nothing\n")

# ---- rule catalogue (rules list --catalogue DIR) --------------------------------------
CAT = os.path.join(HERE, "..", "..", "rules", "catalogue")
def catalogue(name, rule_text=None, manifest=None, facts=None):
    root = os.path.join(HERE, "rules", name)
    shutil.rmtree(root, ignore_errors=True)
    os.makedirs(os.path.join(root, "bad", "1", "rules"))
    shutil.copy(os.path.join(CAT, "facts.json"), os.path.join(root, "facts.json"))
    if facts is not None:
        w(os.path.join("rules", name, "facts.json"), facts)
    m = manifest if manifest is not None else json.dumps(
        {"schema_version": 1, "code": "bad", "edition": "1", "amendment": "1", "title": "bad rules", "notes": ""}, indent=1) + "\n"
    w(os.path.join("rules", name, "bad", "1", "manifest.json"), m)
    if rule_text is not None:
        w(os.path.join("rules", name, "bad", "1", "rules", "bad.rule.json"), rule_text)

def rule(**edits):
    r = {
        "schema_version": 1, "id": "bad.rule", "title": "a bad rule", "clause": "bad 1", "code": "bad",
        "edition": "1", "amendment": "1", "kind": "tool", "scope": "ship", "applicability": "true",
        "check": {"type": "compare", "attained": "ship.gm0_m", "op": ">=", "required": "0.15[m]"},
        "severity": "fail", "message": "m", "recommendation": "r", "confidence": "secondary",
        "rationale": "r", "references": [], "tags": [],
    }
    r.update(edits)
    return json.dumps(r, indent=1) + "\n"

catalogue("unknown_fact", rule(check={"type": "compare", "attained": "ship.no_such_fact_m", "op": ">=", "required": "0.15[m]"}))
catalogue("invalid_json", '{"schema_version": 1, "id": ')
catalogue("huge_exponent", rule(check={"type": "compare", "attained": "ship.gm0_m", "op": ">=", "required": "1e999[m]"}).replace('"clause": "bad 1"', '"clause": 1e999'))
catalogue("deep_nesting", "[" * 100000 + "]" * 100000 + "\n")
catalogue("manifest_missing_code", rule(), manifest='{"schema_version": 1, "edition": "1"}\n')
catalogue("facts_not_json", rule(), facts="not json at all\n")
catalogue("wrong_type_id", rule(id=42))
# Found by fuzz_rules: an expression nested this deep overflowed the parser's stack.
catalogue("deep_expression", rule(applicability="(" * 20000 + "true" + ")" * 20000))

# ---- checkpoints (core test: readCheckpoint) ------------------------------------------
if "--checkpoint" in sys.argv:
    src = open(sys.argv[sys.argv.index("--checkpoint") + 1], "rb").read()
    w("checkpoint/valid.bin", src, binary=True)
    w("checkpoint/truncated_half.bin", src[: len(src) // 2], binary=True)
    w("checkpoint/truncated_header.bin", src[:10], binary=True)
    w("checkpoint/empty.bin", b"", binary=True)
    w("checkpoint/bad_magic.bin", b"NOT-A-CKPT" + src[10:], binary=True)
    flipped = bytearray(src)
    flipped[len(src) // 3] ^= 0x40
    w("checkpoint/bit_flip.bin", bytes(flipped), binary=True)
    w("checkpoint/trailing_garbage.bin", src + b"garbage", binary=True)
