"""Units at the boundary.  Inside the package every quantity is SI: rad/s for speeds, m, kg, N/m, N·s/m.

Convention for model files and the command line: a bare number is SI (rad/s for a speed); a string may carry
a unit (a decimal number and a unit expression, parsed, never evaluated: :func:`quantity`), converted by
pint: ``"50 mm"``, ``"211 GPa"``, ``"0.03 Pa*s"``, ``"26 kN"``, ``"7200 rpm"`` or ``"1.2 Hz"``
(revolutions per second).

Magnitudes: a value more than :data:`FAR` times beyond either end of its plausible range (a key's
``plausible``; :data:`SPEED_PLAUSIBLE` for every speed, in a file or on the command line) is refused by
:func:`refuse_far` naming the key, the value and the range: no unit slip is that large (writing GPa as Pa is
10⁹), and such magnitudes (1e300 kg, 1e-300 m) overflow or underflow the physics.  A value mildly outside is
accepted (a model file warns).
"""

from __future__ import annotations

import functools
import math
import re

from .errors import InputError

RPM = 2.0 * math.pi / 60.0  # rad/s per rpm
EXAMPLES = {"m": "'50 mm'", "Pa": "'211 GPa'", "Pa*s": "'0.03 Pa*s'", "N": "'26 kN'", "rad/s": "'9000 rpm'",
            "kg": "'120 kg'", "kg/m**3": "'7.85 g/cm^3'", "N/m": "'1.2e6 N/mm'", "N*s/m": "'2 kN*s/mm'"}


@functools.cache
def registry():
    """The pint unit registry, built on first use (importing pint costs a fraction of a second)."""
    import pint

    return pint.UnitRegistry()


NUMBER = re.compile(r"\s*([+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?)\s*(.*?)\s*", re.S)
UNIT_TOKEN = re.compile(r"\s*(?:[A-Za-zµμΩ°%]+(?:\s*(?:\*\*|\^)\s*[+-]?[1-4])?|[*/·()])")
MAX_UNIT = 40  # characters of a unit expression
FAR = 1e9  # beyond a plausible end by more than this factor: refused (a unit slip, GPa written as Pa, is 1e9)
SPEED_PLAUSIBLE = (1e-3, 1e6)  # rad/s: 0.01 rpm to 9.5 million rpm (0 is a speed too: standstill)


def far_range(plausible: tuple[float, float]) -> tuple[float, float]:
    """The magnitudes accepted at all for a ``plausible`` range (low, high): :data:`FAR` × beyond either end."""
    return plausible[0] / FAR, plausible[1] * FAR


def refuse_far(value: float, plausible: tuple[float, float], key: str, shown: object, unit: str = "") -> bool:
    """:class:`InputError` naming ``key`` (``shown``: the value as written) when ``|value|`` (≠ 0) lies more than
    :data:`FAR` times beyond ``plausible``; else whether it lies outside ``plausible`` (a warning's matter)."""
    magnitude = abs(value)
    if magnitude == 0.0 or not math.isfinite(magnitude):
        return False
    low, high = plausible
    lowest, highest = far_range(plausible)
    if not lowest <= magnitude <= highest:
        unit = f" {unit}" if unit else ""
        raise InputError(key, shown, f"far outside the plausible range {low:g} to {high:g}{unit} (more than "
                                     f"{FAR:g}× beyond it; a magnitude must be within {lowest:g} to "
                                     f"{highest:g}{unit})")
    return not low <= magnitude <= high


def _parsed(text: str, key: str, value: object, unit: str):
    """(number, pint unit or None) of a quantity string: a decimal number, then at most a unit expression of
    unit names, ``*``, ``/``, ``·``, parentheses and small integer powers (``**2``, ``^-1``).  The text is parsed,
    never evaluated: ``"9**9**9 kg"``, ``"1/0 kg"`` or ``"10**400 kg"`` are no quantity (pint would compute
    them), and a number must be finite."""
    import pint

    def refused():
        return InputError(key, value, f"must be a number in {unit} or a quantity like "
                                      f"{EXAMPLES.get(unit, repr('1 ' + unit))}")

    match = NUMBER.fullmatch(text)
    if match is None:
        raise refused()
    number, written = float(match.group(1)), match.group(2)
    if not math.isfinite(number):
        raise InputError(key, value, "must be finite (a number within ±1.8e308)")
    if not written:
        return number, None
    position = 0
    while position < len(written):
        token = UNIT_TOKEN.match(written, position)
        if token is None or token.end() == position or len(written) > MAX_UNIT:
            raise refused()
        position = token.end()
    try:
        return number, registry().parse_units(written.replace("·", "*").replace("^", "**"))
    except (pint.errors.PintError, ValueError, TypeError, AttributeError, AssertionError, SyntaxError):
        raise refused() from None


def quantity(value: object, unit: str, key: str) -> float:
    """``value`` in the SI ``unit`` (a pint unit expression: ``m``, ``Pa*s``, ``kg/m**3``): a number is taken as
    SI already; a string is a quantity (``"50 mm"``, ``"211 GPa"``) converted by pint, or a bare number."""
    if isinstance(value, bool):
        raise InputError(key, value, f"must be a number in {unit} or a quantity like {EXAMPLES.get(unit, unit)}")
    if isinstance(value, (int, float)):
        return float(value)
    if not isinstance(value, str):
        raise InputError(key, value, f"must be a number in {unit} or a quantity like {EXAMPLES.get(unit, unit)}")
    number, written = _parsed(value, key, value, unit)
    if written is None:  # a bare number in a string: SI
        return number
    try:
        converted = float(registry().Quantity(number, written).to(unit).magnitude)
    except Exception:  # pint's DimensionalityError and friends: "240 rad" is no speed, "5000 %" no mass
        raise InputError(key, value, f"has units of {written:~}, not of {unit} (its dimension is "
                                     f"{written.dimensionality})") from None
    if not math.isfinite(converted):
        raise InputError(key, value, f"is not finite in {unit}")
    return converted


def speed(value: object, key: str = "speed") -> float:
    """A finite speed in rad/s from a number (rad/s) or a string with a unit (``"7200 rpm"``, ``"754 rad/s"``,
    ``"120 Hz"``: hertz are revolutions per second, 2π rad/s each); a magnitude far beyond
    :data:`SPEED_PLAUSIBLE` is refused (:func:`refuse_far`): ``--speed 1e300`` overflowed the physics."""
    value_in_rad_s = _speed(value, key)
    if not math.isfinite(value_in_rad_s):
        raise InputError(key, value, "a speed must be finite (rad/s, or a string like '7200 rpm')")
    refuse_far(value_in_rad_s, SPEED_PLAUSIBLE, key, value, "rad/s")
    return value_in_rad_s


def _speed(value: object, key: str) -> float:
    if isinstance(value, str):
        try:
            number, written = _parsed(value, key, value, "rad/s")
        except InputError:
            number, written = _parsed(value.lower(), key, value, "rad/s")  # "RPM", "HZ" as the old parser read
            value = value.lower()
        if written is not None and "hertz" in str(written):
            try:
                return float(registry().Quantity(number, written).to("Hz").magnitude) * 2.0 * math.pi
            except Exception:
                raise InputError(key, value, "expected a speed like '7200 rpm', '754 rad/s' or '120 Hz'") from None
    try:
        return quantity(value, "rad/s", key)
    except InputError:
        raise InputError(key, value, "expected a speed: a number in rad/s or a string like '7200 rpm', "
                                     "'754 rad/s'") from None


def to_rpm(omega: float) -> float:
    """rad/s to rpm."""
    return omega / RPM


def display_unit(text: str | None) -> tuple[str, float]:
    """(unit name, rad/s per unit) in which to show speeds to a user who wrote ``text`` (e.g. ``"0:9000rpm:50"``):
    rpm or Hz when the text names them, rad/s otherwise."""
    lowered = (text or "").lower()
    if "rpm" in lowered:
        return "rpm", RPM
    if "hz" in lowered:
        return "Hz", 2.0 * math.pi  # hertz as revolutions per second
    return "rad/s", 1.0
