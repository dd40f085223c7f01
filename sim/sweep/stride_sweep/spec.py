"""The sweep file (docs/sweeps.md): a base scenario and the axes of a push-recovery map."""
import math
import os
import re
from dataclasses import dataclass

from .xmlfile import read_xml

ENGINES = ("ode", "ideal")
NAME = re.compile(r"^[A-Za-z0-9_.-]+$")


@dataclass(frozen=True)
class Variant:
    """One set-up of the map: another hierarchy file, parameter values at t = 0, perturbations of the
    simulated robot."""
    name: str
    hierarchy: str = None          # absolute path, None = the scenario's own
    sets: tuple = ()               # ("object.parameter", "value") pairs, passed as stride-sim --set
    perturbs: tuple = ()           # ("key", "value") pairs, passed as stride-sim --perturb key=value


@dataclass(frozen=True)
class Magnitudes:
    """Impulse magnitudes [N·s]: a grid of values, or a bisection per cell between low and high."""
    values: tuple = ()             # grid mode when not empty
    low: float = 0.0
    high: float = 0.0
    resolution: float = 0.0

    @property
    def bisect(self):
        return not self.values


@dataclass(frozen=True)
class Phases:
    """Push times: origin + i · cycle / count, i = 0 .. count − 1 (scenario time, seconds)."""
    origin: float
    cycle: float
    count: int

    def time(self, index):
        return round(self.origin + index * self.cycle / self.count, 9)


@dataclass(frozen=True)
class SweepSpec:
    name: str
    file: str
    scenario: str
    engines: tuple
    directions_deg: tuple
    phases: Phases
    pulses_s: tuple
    magnitudes: Magnitudes
    bodies: tuple
    variants: tuple
    after_push_s: float
    settle_window_s: float
    period_s: float = None         # None = the scenario's control period
    jstar_start_time_s: float = None  # None = derived (see model_limit.py)

    def duration(self, push_time_s, pulse_s):
        """Run length: the push's end, then after_push, then one settle window (the strict survival)."""
        return round(push_time_s + pulse_s + self.after_push_s + self.settle_window_s, 6)


TOP_LEVEL = ("scenario", "engines", "directions", "phases", "pulses", "magnitude", "contact", "variants",
             "run", "model_limit")


def load_sweep(path):
    root = read_xml(path)
    if root.tag != "sweep":
        raise root.error("the root element must be <sweep>")
    root.check(("name", "version"), TOP_LEVEL)
    if root.attrs.get("version", "1") != "1":
        raise root.error(f"version=\"{root.attrs['version']}\" is not supported (expected 1)")
    name = _name(root, "name")
    scenario = root.only_child("scenario", required=True)
    scenario.check(("file",))
    run = root.only_child("run")
    if run is not None:
        run.check(("after_push", "settle_window", "period"))
    model_limit = root.only_child("model_limit")
    if model_limit is not None:
        model_limit.check(("start_time",))
    return SweepSpec(
        name=name,
        file=os.path.abspath(root.file),
        scenario=scenario.path("file"),
        engines=_engines(root.only_child("engines")),
        directions_deg=_directions(root.only_child("directions")),
        phases=_phases(root.only_child("phases", required=True)),
        pulses_s=_pulses(root.only_child("pulses")),
        magnitudes=_magnitudes(root.only_child("magnitude", required=True)),
        bodies=_bodies(root.only_child("contact")),
        variants=_variants(root.only_child("variants")),
        after_push_s=run.number("after_push", 4.0, minimum=4.0) if run is not None else 4.0,
        settle_window_s=run.number("settle_window", 1.6, positive=True) if run is not None else 1.6,
        period_s=run.number("period", positive=True) if run is not None and "period" in run.attrs else None,
        jstar_start_time_s=(model_limit.number("start_time", minimum=0.0)
                            if model_limit is not None else None),
    )


def _name(element, attribute):
    value = element.text(attribute)
    if not NAME.match(value):
        raise element.error(f"{attribute}=\"{value}\" must be letters, digits, '_', '-' or '.'")
    return value


def _engines(element):
    if element is None:
        return ("ode",)
    element.check(("names",))
    names = element.words("names")
    for n in names:
        if n not in ENGINES:
            raise element.error(f"engine '{n}' is unknown (expected: {', '.join(ENGINES)})")
    return _unique(element, "names", names)


def _directions(element):
    """Degrees from +x (world) towards +y: count equal steps from 0, or an explicit list."""
    if element is None:
        return tuple(360.0 * i / 8 for i in range(8))
    element.check(("count", "degrees"))
    if ("count" in element.attrs) == ("degrees" in element.attrs):
        raise element.error("give exactly one of count=\"N\" (N directions from 0°) or degrees=\"...\"")
    if "count" in element.attrs:
        n = element.integer("count", minimum=1)
        return tuple(round(360.0 * i / n, 9) for i in range(n))
    return _unique(element, "degrees", tuple(d % 360.0 for d in element.numbers("degrees")))


def _phases(element):
    element.check(("origin", "cycle", "count"))
    return Phases(origin=element.number("origin", minimum=0.0),
                  cycle=element.number("cycle", 1.6, positive=True),
                  count=element.integer("count", 16, minimum=1))


def _pulses(element):
    if element is None:
        return (0.001,)
    element.check(("durations",))
    return _unique(element, "durations", element.numbers("durations", positive=True))


def _magnitudes(element):
    element.check(("values", "low", "high", "resolution"))
    grid = "values" in element.attrs
    bisect = any(a in element.attrs for a in ("low", "high", "resolution"))
    if grid == bisect:
        raise element.error("give either values=\"...\" (a grid, N·s) or low, high and resolution (a bisection)")
    if grid:
        return Magnitudes(values=tuple(sorted(_unique(element, "values", element.numbers("values", minimum=0.0)))))
    low = element.number("low", minimum=0.0)
    high = element.number("high", positive=True)
    resolution = element.number("resolution", positive=True)
    if high <= low:
        raise element.error(f"high=\"{element.attrs['high']}\" must be above low=\"{element.attrs['low']}\"")
    if math.ceil(math.log2((high - low) / resolution)) > 30:
        raise element.error("resolution is too fine for the range (more than 30 halvings)")
    return Magnitudes(low=low, high=high, resolution=resolution)


def _bodies(element):
    if element is None:
        return ("torso",)
    element.check(("bodies",))
    return _unique(element, "bodies", element.words("bodies"))


PERTURBATIONS = ("mass", "com", "friction", "q_noise", "v_noise", "latency", "seed")


def _perturbation(element):
    """<perturb key="mass" value="0.05"/>: one stride-sim --perturb (docs/sim.md, "Perturbations")."""
    element.check(("key", "value"))
    key = element.text("key")
    if key not in PERTURBATIONS:
        raise element.error(f"attribute 'key': '{key}' is not one of {', '.join(PERTURBATIONS)}")
    element.number("value", minimum=0)  # stride-sim checks each key's own range
    return key, element.text("value")


def _variants(element):
    if element is None:
        return (Variant("base"),)
    element.check((), ("variant",))
    if not element.children:
        raise element.error("no <variant> inside (remove <variants> to use the scenario as it is)")
    variants, seen = [], set()
    for v in element.children:
        v.check(("name", "hierarchy"), ("set", "perturb"))
        name = _name(v, "name")
        if name in seen:
            raise v.error(f"variant name '{name}' is used twice")
        seen.add(name)
        sets, perturbs = [], []
        for s in v.children:
            if s.tag == "perturb":
                perturbs.append(_perturbation(s))
                continue
            s.check(("object", "parameter", "value"))
            obj, parameter, value = s.text("object"), s.text("parameter"), s.text("value")
            if "=" in obj or "." in obj or "=" in parameter:
                raise s.error("object and parameter are plain names (no '.' in the object, no '=')")
            sets.append((f"{obj}.{parameter}", value))
        hierarchy = v.path("hierarchy") if "hierarchy" in v.attrs else None
        variants.append(Variant(name, hierarchy, tuple(sets), tuple(perturbs)))
    return tuple(variants)


def _unique(element, attribute, values):
    if len(set(values)) != len(values):
        raise element.error(f"attribute '{attribute}' repeats a value")
    return tuple(values)
