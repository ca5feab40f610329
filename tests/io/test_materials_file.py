"""Model files with materials and disks: the same rotor as written in SI numbers, and errors naming the key."""

import copy

import pytest

from antiresonance.errors import InputError
from antiresonance.io.model_file import build
from antiresonance.models.materials import MATERIALS

SI = {
    "model": {"type": "shaft_line"},
    "rotor": {"start": "left", "youngs_modulus": 6.9e10, "density": 2700.0, "poisson_ratio": 0.33},
    "segment": [{"length": 0.5, "outer_diameter": 0.05, "divisions": 2, "end": "disk"},
                {"length": 0.5, "outer_diameter": 0.05, "divisions": 2, "end": "right",
                 "youngs_modulus": 2.1e11, "density": 7850.0, "poisson_ratio": 0.3}],
    "added_mass": [{"station": "disk", "mass": 0.0}],
    "bearing": [{"station": "left", "stiffness": [[1e7, 0], [0, 1e7]], "damping": [[1e3, 0], [0, 1e3]]},
                {"station": "right", "stiffness": [[1e7, 0], [0, 1e7]], "damping": [[1e3, 0], [0, 1e3]]}],
    "runup": {"speed_end": 500.0, "acceleration": 100.0},
}


def disk_si(data, outer, inner, width, rho):
    import math
    m = rho * math.pi / 4 * (outer ** 2 - inner ** 2) * width
    data["added_mass"] = [{"station": "disk", "mass": m, "polar": m * (outer ** 2 + inner ** 2) / 8,
                           "diametral": m * ((outer ** 2 + inner ** 2) / 16 + width ** 2 / 12)}]
    return data


def test_materials_and_disk_geometry_give_the_rotor_written_in_si():
    si = build(disk_si(copy.deepcopy(SI), 0.3, 0.05, 0.04, 7850.0)).model
    data = copy.deepcopy(SI)
    data["rotor"] = {"start": "left", "material": "aluminium"}
    data["segment"][1] = {"length": "500 mm", "outer_diameter": "5 cm", "divisions": 2, "end": "right",
                          "material": "my_steel"}
    data["materials"] = {"my_steel": {"youngs_modulus": "210 GPa", "density": 7850.0}}
    del data["added_mass"]
    data["disk"] = [{"station": "disk", "outer_diameter": "300 mm", "inner_diameter": 0.05, "width": "40 mm",
                     "material": "steel"}]
    ours = build(data).model
    assert [s.youngs_modulus for s in ours.segments] == [s.youngs_modulus for s in si.segments]
    assert [s.poisson_ratio for s in ours.segments] == [s.poisson_ratio for s in si.segments]
    for a, b in zip(ours.lumped_inertia(), si.lumped_inertia()):
        assert a == pytest.approx(b, rel=1e-12)
    assert ours.segments[0].density == MATERIALS["aluminium"].density


@pytest.mark.parametrize("change, key, fragment", [
    (lambda d: d.update(rotor={"start": "left", "material": "unobtainium"}), "rotor.material", "unknown material"),
    (lambda d: d["rotor"].update(material="steel"), "rotor.youngs_modulus", "give either material"),
    (lambda d: d["segment"][1].update(material="steel"), "segment[1].youngs_modulus", "give either material"),
    (lambda d: d.update(materials={"x": {"density": 1000.0}}), "materials.x.youngs_modulus", "required"),
    (lambda d: d.update(materials={"x": {"youngs_modulus": 1e11, "density": 1e3, "nu": 0.3}}), "materials.x.nu",
     "unknown key"),
    (lambda d: d.update(disk=[{"station": "disk", "outer_diameter": 0.3, "width": 0.04, "material": "steel",
                               "density": 7850.0}]), "disk[0].density", "give either material"),
    (lambda d: d.update(disk=[{"station": "disk", "outer_diameter": 0.3, "width": -0.04}]), "disk[0].width", "> 0"),
])
def test_material_and_disk_errors_name_the_key(change, key, fragment):
    data = copy.deepcopy(SI)
    change(data)
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == key and fragment in str(error.value)


def test_a_built_in_material_is_not_redefined():
    """Issue 21: ``[materials.steel]`` replaced the built-in steel silently for every ``material = "steel"``;
    now it is refused naming the table, unless it restates the built-in's values exactly."""
    data = copy.deepcopy(SI)
    data["rotor"] = {"start": "left", "material": "steel"}
    data["materials"] = {"steel": {"youngs_modulus": "200 GPa", "density": 7850.0}}
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == "materials.steel" and "redefines the built-in material steel" in str(error.value)
    steel = MATERIALS["steel"]
    data["materials"] = {"steel": {"youngs_modulus": steel.youngs_modulus, "density": steel.density,
                                   "poisson_ratio": steel.poisson_ratio}}
    assert build(data).model.segments[0].youngs_modulus == steel.youngs_modulus


def test_two_bearings_on_one_station_are_refused_naming_the_second():
    """Issue 21: a second [[bearing]] at a station added to the first silently (the format has one per station)."""
    data = copy.deepcopy(SI)
    data["bearing"].append({"station": "left", "stiffness": [[1e7, 0], [0, 1e7]], "damping": [[1e3, 0], [0, 1e3]]})
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == "bearing[2].station" and error.value.value == "left"
    assert "bearing[0] is at this station already" in str(error.value)


@pytest.mark.parametrize("change, key", [
    (lambda d: d["segment"][0].update(length=1e-300), "segment[0].length"),
    (lambda d: d["segment"][0].update(length="1e300 m"), "segment[0].length"),
    (lambda d: d["added_mass"][0].update(mass=1e300), "added_mass[0].mass"),
    (lambda d: d["runup"].update(speed_end=1e300), "runup.speed_end"),
])
def test_magnitudes_far_beyond_the_plausible_range_are_refused(change, key):
    """Issue 21: more than 1e9 × beyond a key's plausible range (``x-plausible``) is an error naming the key and
    the range; mildly outside stays a warning."""
    data = copy.deepcopy(SI)
    change(data)
    with pytest.raises(InputError) as error:
        build(data)
    assert error.value.key == key and "far outside the plausible range" in error.value.allowed
