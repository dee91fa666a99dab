#!/usr/bin/env python3
"""Perturbed A1 models (MJCF, MuJoCo 2.2.2) for robustness tests: the robot the controller was not tuned on.

Starts from the robot parameter YAML (config/a1.yaml by default) and changes what a real A1 or another
description of it could plausibly differ in, then writes the MJCF with scripts/gen_models.py's own
generator (imported, not copied), so everything not perturbed is exactly mjcf/a1.xml.

The space (each key of --set, with its allowed range; unset keys keep the YAML's value):
  damping            N m s/rad, every joint      [0, 3]        (a1.yaml: hip 1, thigh 2, calf 2)
  frictionloss       N m, every joint             [0, 0.3]      (a1.yaml: 0.2)
  armature           kg m^2, every joint          [0.004, 0.02] (a1.yaml: 0.01)
  trunk_mass_scale   trunk mass and inertia x     [0.8, 1.2]
  link_mass_scale    hip/thigh/calf mass, inertia x [0.8, 1.2]   (same shape, new mass)
  foot_radius        m                            [0.018, 0.025] (a1.yaml and the controller: 0.02)
  payload_mass       kg                           [0, 2]        a body `payload` welded in the trunk
  payload_x/_y/_z    m, the payload's centre of mass from the trunk's  [-0.03, 0.03]
The payload is a point-like mass (a 2 cm solid-sphere inertia, a visual-only sphere, no collision).

Usage (with /usr/bin/python3, which has the yaml module; from any folder):
  scripts/perturb_models.py --list                                   # the named corners and their values
  scripts/perturb_models.py --corner soft --out FILE.xml
  scripts/perturb_models.py --all-corners test/models/corners        # every corner as <name>.xml
  scripts/perturb_models.py --set damping=0 --set trunk_mass_scale=0.8 --out FILE.xml
  scripts/perturb_models.py --corner soft --set foot_radius=0.02 --out FILE.xml   # a corner, overridden
Output depends only on the parameters (never on --out or the time): test/model/test_perturbed_models.cpp
regenerates the committed corners and compares them byte for byte. A bad argument exits 2 with one line
naming it.
"""
import argparse
import copy
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gen_models  # noqa: E402  (scripts/gen_models.py: load_params, gen_mjcf, fmt, vec, write)

PROG = "perturb_models.py"
REPO_ROOT = gen_models.REPO_ROOT
DEFAULT_PARAMS = os.path.join(REPO_ROOT, "config", "a1.yaml")
CORNER_DIR = "test/models/corners"

# key -> (min, max, meaning). Order is the canonical order of the header's command line.
SPACE = [
    ("damping", 0.0, 3.0, "joint damping, N m s/rad, every joint"),
    ("frictionloss", 0.0, 0.3, "joint friction loss, N m, every joint"),
    ("armature", 0.004, 0.02, "joint armature, kg m^2, every joint"),
    ("trunk_mass_scale", 0.8, 1.2, "trunk mass and inertia factor"),
    ("link_mass_scale", 0.8, 1.2, "hip, thigh and calf mass and inertia factor"),
    ("foot_radius", 0.018, 0.025, "foot sphere radius, m"),
    ("payload_mass", 0.0, 2.0, "payload rigidly in the trunk, kg"),
    ("payload_x", -0.03, 0.03, "payload centre of mass from the trunk's, x, m"),
    ("payload_y", -0.03, 0.03, "payload centre of mass from the trunk's, y, m"),
    ("payload_z", -0.03, 0.03, "payload centre of mass from the trunk's, z, m"),
]
KEYS = [k for k, _, _, _ in SPACE]
RANGE = {k: (lo, hi) for k, lo, hi, _ in SPACE}

PAYLOAD_SPHERE_RADIUS = 0.02  # m: the payload's inertia is a solid sphere's of this radius (point-like)

# Named corners of the space. Each is a dict of --set values on top of the YAML.
CORNERS = [
    ("soft", "no joint damping or friction, lightest armature, links and trunk -20 %, 18 mm feet",
     {"damping": 0.0, "frictionloss": 0.0, "armature": 0.004, "trunk_mass_scale": 0.8, "link_mass_scale": 0.8,
      "foot_radius": 0.018}),
    ("stiff", "most joint damping and friction, heaviest armature, links and trunk +20 %, 25 mm feet",
     {"damping": 3.0, "frictionloss": 0.3, "armature": 0.02, "trunk_mass_scale": 1.2, "link_mass_scale": 1.2,
      "foot_radius": 0.025}),
    ("payload_front", "nominal with a 2 kg payload 3 cm ahead of the trunk's centre of mass",
     {"payload_mass": 2.0, "payload_x": 0.03}),
    ("payload_back_high", "2 kg payload 3 cm behind and 3 cm above the trunk's centre of mass, no joint damping",
     {"damping": 0.0, "payload_mass": 2.0, "payload_x": -0.03, "payload_z": 0.03}),
    ("heavy_frictionless", "trunk and links +20 %, no joint damping or friction, heaviest armature",
     {"damping": 0.0, "frictionloss": 0.0, "armature": 0.02, "trunk_mass_scale": 1.2, "link_mass_scale": 1.2}),
    ("light_damped", "trunk and links -20 %, most joint damping and friction, lightest armature",
     {"damping": 3.0, "frictionloss": 0.3, "armature": 0.004, "trunk_mass_scale": 0.8, "link_mass_scale": 0.8}),
    # Mixed corners.
    ("undamped_big_feet", "nominal masses; no joint damping or friction, lightest armature, 25 mm feet "
     "(the controller assumes 20 mm): the joint-damping cancellation and the foot radius without a mass change",
     {"damping": 0.0, "frictionloss": 0.0, "armature": 0.004, "foot_radius": 0.025}),
    ("payload_side_heavy", "trunk and links +20 % and a 2 kg payload 3 cm to the left and 3 cm up "
     "(16.9 kg, the heaviest corner, with a roll moment the MPC does not model)",
     {"trunk_mass_scale": 1.2, "link_mass_scale": 1.2, "payload_mass": 2.0, "payload_y": 0.03, "payload_z": 0.03}),
    # Not a corner: a random point of the space (issue 10's outside-style sweep, 2026-12-22) kept as a
    # regression case. Light links, little joint damping, 18 mm feet, a 0.76 kg payload ahead, right and up:
    # pushing 5-5.5 kg, F_b wound past what the MPC's pyramid can push with the robot's weight estimate and the
    # box was tipped by the first push (docs/ARCHITECTURE.md, "Known limits on the robot matrix").
    ("light_legs", "links -20 %, little joint damping and friction loss, 18 mm feet, a 0.76 kg payload "
     "(a random point of the space, not a corner: the box tipped by the first push)",
     {"damping": 0.1012, "frictionloss": 0.1447, "armature": 0.0088, "trunk_mass_scale": 0.9895,
      "link_mass_scale": 0.8022, "foot_radius": 0.018, "payload_mass": 0.7594, "payload_x": 0.0155,
      "payload_y": -0.012, "payload_z": 0.0248}),
]
CORNER_BY_NAME = {n: (d, v) for n, d, v in CORNERS}


class ArgError(Exception):
    pass


class Parser(argparse.ArgumentParser):
    """argparse, but a bad argument is one line naming it, exit status 2."""

    def error(self, message):
        sys.stderr.write("%s: %s\n" % (PROG, message))
        sys.exit(2)


def fail(message):
    sys.stderr.write("%s: %s\n" % (PROG, message))
    sys.exit(2)


def parse_set(item):
    """'key=value' -> (key, float), range-checked; ArgError names the argument."""
    if "=" not in item:
        raise ArgError("--set %s: expected key=value (keys: %s)" % (item, ", ".join(KEYS)))
    key, text = item.split("=", 1)
    key = key.strip()
    if key not in RANGE:
        raise ArgError("--set %s: unknown key '%s' (keys: %s)" % (item, key, ", ".join(KEYS)))
    try:
        value = float(text)
    except ValueError:
        raise ArgError("--set %s: '%s' is not a number" % (key, text))
    if value != value or value in (float("inf"), float("-inf")):
        raise ArgError("--set %s: '%s' is not a finite number" % (key, text))
    lo, hi = RANGE[key]
    if value < lo - 1e-12 or value > hi + 1e-12:
        raise ArgError("--set %s: %s is outside [%s, %s]" % (key, gen_models.fmt(value), gen_models.fmt(lo),
                                                            gen_models.fmt(hi)))
    return key, value


def check_values(values):
    """A payload offset without payload mass is meaningless: refuse it rather than ignore it."""
    has_offset = any(values.get(k, 0.0) != 0.0 for k in ("payload_x", "payload_y", "payload_z"))
    if has_offset and values.get("payload_mass", 0.0) == 0.0:
        raise ArgError("--set payload_x/payload_y/payload_z: a payload offset needs payload_mass > 0")


def scaled(x, s):
    """x * s to 10 significant digits, so that 4.713 x 0.8 is written 3.7704, not 3.7704000000000004."""
    return float("%.10g" % (x * s))


def perturb(p, values):
    """A deep copy of the gen_models params dict with `values` applied."""
    q = copy.deepcopy(p)
    j, legs, trunk = q["joints"], q["legs"], q["trunk"]
    if "damping" in values:
        j["damping"] = [values["damping"]] * 3
    if "frictionloss" in values:
        j["frictionloss"] = values["frictionloss"]
    if "armature" in values:
        j["armature"] = values["armature"]
    if "trunk_mass_scale" in values:
        s = values["trunk_mass_scale"]
        trunk["mass"] = scaled(trunk["mass"], s)
        trunk["inertia"] = [scaled(i, s) for i in trunk["inertia"]]
    if "link_mass_scale" in values:
        s = values["link_mass_scale"]
        for link in ("hip", "thigh", "calf"):
            legs[link]["mass"] = scaled(legs[link]["mass"], s)
            legs[link]["inertia"] = [scaled(i, s) for i in legs[link]["inertia"]]
    if "foot_radius" in values:
        legs["foot_radius"] = values["foot_radius"]
    return q


def payload_xml(p, values):
    m = values.get("payload_mass", 0.0)
    if m <= 0.0:
        return None
    com = p["trunk"]["com"]
    pos = [com[0] + values.get("payload_x", 0.0), com[1] + values.get("payload_y", 0.0),
           com[2] + values.get("payload_z", 0.0)]
    i = float("%.10g" % (0.4 * m * PAYLOAD_SPHERE_RADIUS ** 2))
    v = gen_models.vec
    return ("      <body name=\"payload\" pos=\"%s\">\n"
            "        <inertial pos=\"0 0 0\" mass=\"%s\" diaginertia=\"%s\"/>\n"
            "        <geom name=\"payload_visual\" type=\"sphere\" size=\"%s\" contype=\"0\" conaffinity=\"0\" "
            "group=\"1\"/>\n"
            "      </body>\n" % (v(pos), gen_models.fmt(m), v([i, i, i]), gen_models.fmt(PAYLOAD_SPHERE_RADIUS)))


def command_line(corner, values, overrides):
    parts = ["scripts/perturb_models.py"]
    if corner:
        parts += ["--corner", corner]
    for k in KEYS:
        if k in overrides:
            parts += ["--set", "%s=%s" % (k, gen_models.fmt(overrides[k]))]
    return " ".join(parts)


def generate(params_path, corner, overrides):
    """The MJCF text for a corner (or None) plus --set overrides."""
    values = dict(CORNER_BY_NAME[corner][1]) if corner else {}
    values.update(overrides)
    check_values(values)
    base = gen_models.load_params(params_path)
    p = perturb(base, values)
    src = gen_models.source_name(params_path)
    text = gen_models.gen_mjcf(p, src)
    lines = text.split("\n")
    assert lines[0].startswith("<!-- generated by scripts/gen_models.py"), lines[0]
    cmd = command_line(corner, values, overrides)
    if os.path.abspath(params_path) != DEFAULT_PARAMS:
        cmd += " --params " + src
    header = ["<!-- generated by %s from %s with scripts/gen_models.py's generator — do not edit" % (cmd, src)]
    if corner:
        header.append("     corner %s: %s" % (corner, CORNER_BY_NAME[corner][0]))
    applied = ", ".join("%s=%s" % (k, gen_models.fmt(values[k])) for k in KEYS if k in values)
    header.append("     perturbation: %s (everything else as %s)" % (applied or "none", src))
    if corner:
        header.append("     regenerate every corner: scripts/perturb_models.py --all-corners %s -->" % CORNER_DIR)
    else:
        header[-1] += " -->"
    lines = header + lines[1:]
    text = "\n".join(lines)
    pl = payload_xml(p, values)
    if pl:
        anchor = '      <freejoint name="floating_base"/>\n'
        at = text.index(anchor)
        at = text.index("\n", text.index("<inertial", at)) + 1  # after the trunk's own inertial
        text = text[:at] + pl + text[at:]
    return text


def main(argv=None):
    ap = Parser(prog=PROG, description="Perturbed A1 MJCF models (see the module docstring).")
    ap.add_argument("--params", default=DEFAULT_PARAMS, help="robot parameter YAML (default config/a1.yaml)")
    ap.add_argument("--corner", help="a named corner (see --list)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="one parameter of the space")
    ap.add_argument("--out", help="output MJCF file (with --corner or --set)")
    ap.add_argument("--all-corners", metavar="OUTDIR", help="write every corner as OUTDIR/<name>.xml")
    ap.add_argument("--list", action="store_true", help="print the corners and their values")
    args = ap.parse_args(argv)

    try:
        overrides = {}
        for item in args.set:
            k, v = parse_set(item)
            if k in overrides:
                raise ArgError("--set %s: given twice" % k)
            overrides[k] = v
        if args.corner is not None and args.corner not in CORNER_BY_NAME:
            raise ArgError("--corner %s: unknown corner (known: %s)" % (args.corner, ", ".join(CORNER_BY_NAME)))
        if not os.path.isfile(args.params):
            raise ArgError("--params %s: no such file" % args.params)
        modes = sum([bool(args.list), args.all_corners is not None, args.corner is not None or bool(overrides)])
        if modes != 1:
            raise ArgError("--corner/--set, --all-corners, --list: give exactly one of these modes")
        if (args.list or args.all_corners is not None) and args.out is not None:
            raise ArgError("--out: only with --corner or --set")
        if args.all_corners is not None and overrides:
            raise ArgError("--set: not with --all-corners")
        if (args.corner is not None or overrides) and not args.out:
            raise ArgError("--out: required with --corner or --set")

        if args.list:
            for name, desc, values in CORNERS:
                print("%-20s %s" % (name, " ".join("%s=%s" % (k, gen_models.fmt(values[k])) for k in KEYS
                                                    if k in values)))
                print("%-20s   %s" % ("", desc))
            return 0
        if args.all_corners is not None:
            texts = [(n, generate(args.params, n, {})) for n, _, _ in CORNERS]
            for n, t in texts:
                gen_models.write(os.path.join(args.all_corners, n + ".xml"), t)
            return 0
        text = generate(args.params, args.corner, overrides)
    except ArgError as e:
        fail(str(e))
    gen_models.write(args.out, text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
