"""The peak table of ``runup`` and ``response`` lists each maximum once (issue 21 item 8: the windows of close
critical speeds overlap, and the same maximum was listed under each of them, at a window's edge)."""

from antiresonance.commands.common import distinct_peaks, peak_table


def row(dof, near, near_speed, speed, amplitude, interior=True):
    return {"dof": dof, "near": near, "near_speed_rad_s": near_speed, "speed_rad_s": speed, "amplitude_m": amplitude,
            "interior": interior}


def test_a_maximum_found_near_two_criticals_is_listed_once():
    rows = [row("disc_y", "critical 1", 83.0, 97.7, 7e-6, interior=False),  # the edge of critical 1's window
            row("disc_y", "critical 2", 87.0, 100.3, 7.2e-6),  # the true maximum, inside critical 2's
            row("disc_z", "critical 1", 83.0, 90.0, 5e-6), row("disc_z", "critical 2", 87.0, 90.0, 5e-6),
            row("disc_r", "critical 5", 1000.0, 1200.0, 1e-6, interior=False)]  # an edge with no maximum near
    kept = distinct_peaks(rows)
    assert [(r["dof"], r["near"]) for r in kept] == [("disc_y", "critical 2"), ("disc_z", "critical 2"),
                                                     ("disc_r", "critical 5")]
    table = peak_table(rows)
    assert table.count("disc_y") == 1 and table.count("disc_z") == 1 and "(window edge)" in table
