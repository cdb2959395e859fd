"""Controllers written in Python on both plants: re-implementations of the twisting law (jerk
level) and of Kanayama's (velocity level) give the C++ laws' logs bit for bit; the GIL is
free while C++ runs."""

import math
import threading
import time

import pytest

import skidpad
from conftest import scenario


def tracking_errors(body, ref):  # core/errors.cpp
    dx, dy = body.p_WM[0] - ref.p_WMr[0], body.p_WM[1] - ref.p_WMr[1]
    c, s = math.cos(body.theta), math.sin(body.theta)
    w = math.remainder(body.theta - ref.theta_r, 2.0 * math.pi)
    if w <= -math.pi:
        w += 2.0 * math.pi
    return {"x": dx * c + dy * s, "y": dx * -s + dy * c, "theta": w,
            "v_x": body.v_x - ref.v_xr, "v_y": body.v_y - ref.v_yr,
            "v_theta": body.v_theta - ref.v_thetar}


def sinc(a):
    if abs(a) < 1e-2:
        a2 = a * a
        return 1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0))
    return math.sin(a) / a


def cosc(a):
    if abs(a) < 1e-2:
        a2 = a * a
        return a / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0 * (1.0 - a2 / 56.0)))
    return (1.0 - math.cos(a)) / a


class Twisting(skidpad.Controller):
    """The paper's law (9), (10) on the sliding variables (7), (8), sdot from the model."""
    name = "py-twisting"
    level = "jerk"

    def __init__(self, scenario):
        super().__init__()
        self.l, self.d = scenario.robot.l, scenario.robot.d
        c = scenario.controller
        self.g1, self.g2, self.g3 = c.lambda1, c.lambda2, c.lambda3
        self.gains = ((c.lambda_m1, c.lambda_M1), (c.lambda_m2, c.lambda_M2))

    def step(self, t, body, ref):
        l, d = self.l, self.d
        e = tracking_errors(body, ref)
        A = ref.v_xr - d / l * ref.v_thetar
        B = ref.v_yr
        p1 = ref.v_thetar / l
        p2 = cosc(e["theta"]) * A - sinc(e["theta"]) * B
        p3 = sinc(e["theta"]) * A + cosc(e["theta"]) * B
        de_x = p1 * e["y"] + p2 * e["theta"] + e["v_x"] + (e["y"] - d) / l * e["v_theta"]
        de_y = -p1 * e["x"] + p3 * e["theta"] + e["v_y"] - e["x"] / l * e["v_theta"]
        de_theta = e["v_theta"] / l
        dA = ref.dv_xr - d / l * ref.dv_thetar
        dB = ref.dv_yr
        sn, cs = math.sin(e["theta"]), math.cos(e["theta"])
        p3_theta = A * sn + B * (1.0 - cs)
        dp3_theta = dA * sn + dB * (1.0 - cs) + (A * cs + B * sn) * de_theta
        c = l * self.g3 / d
        s = (e["v_y"] + self.g2 * e["y"] + p3_theta, e["v_theta"] + self.g1 * e["theta"] - c * e["x"])
        ds = ((body.a_y - ref.dv_yr) + self.g2 * de_y + dp3_theta,
              (body.a_theta - ref.dv_thetar) + self.g1 * de_theta - c * de_x)
        w = []
        for (lm, lM), si, dsi in zip(self.gains, s, ds):
            sgn = (si > 0.0) - (si < 0.0)
            w.append(-(lm if si * dsi <= 0.0 else lM) * sgn)
        u = (w[0] + ref.ddv_yr, w[1] + ref.ddv_thetar)
        return skidpad.Command(u, level="jerk", w_tilde=w, s=s, ds=ds)


class Kanayama(skidpad.Controller):
    """Kanayama et al. 1990 on the error posture of N, velocity level (control/kanayama.cpp)."""
    level = "velocity"

    def __init__(self, scenario):
        super().__init__()
        self.l, self.d = scenario.robot.l, scenario.robot.d
        k = scenario.controller.kanayama
        self.kx, self.ky, self.kt = k.Kx, k.Ky, k.Ktheta

    def step(self, t, body, ref):
        e = tracking_errors(body, ref)
        e_x = -(e["y"] - self.d * (1.0 - math.cos(e["theta"])))
        e_y = e["x"] + self.d * math.sin(e["theta"])
        e_theta = -e["theta"]
        v_r, omega_r = ref.v_yr, ref.v_thetar / self.l
        v = v_r * math.cos(e_theta) + self.kx * e_x
        omega = omega_r + v_r * (self.ky * e_y + self.kt * math.sin(e_theta))
        return skidpad.Command((v, self.l * omega), level="velocity")


def same_log(a, b):
    assert a.columns == b.columns
    for c in a.columns:
        assert a.log[c].tobytes() == b.log[c].tobytes(), c


@pytest.mark.parametrize("plant", ["paper", "mujoco"])
@pytest.mark.parametrize("law, cpp_type, name, level_column", [
    (Twisting, "twisting", "py-twisting", "w1_mps3"),
    (Kanayama, "kanayama", "Kanayama", "v_y_cmd_mps")])
def test_python_law_is_the_cpp_law_bit_for_bit(law, cpp_type, name, level_column, plant):
    s = skidpad.Scenario.load(scenario("paper-circle"),
                              set={"simulation.plant": plant, "simulation.duration": 16})
    cpp = skidpad.run(s, controller=cpp_type)
    py = skidpad.run(s, controller=law(s))
    assert py.controller == name and py.status == cpp.status == "ok"
    assert level_column in py.log
    same_log(py, cpp)
    assert py.metrics["position_error_m"] == cpp.metrics["position_error_m"]


def test_the_gil_is_released_while_cpp_runs():
    s = skidpad.Scenario.load(scenario("paper-circle"), set={"simulation.plant": "mujoco"})
    ticks, running = [], threading.Event()

    def count():
        running.set()
        while len(ticks) < 10**6 and not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    done = threading.Event()
    counter = threading.Thread(target=count)
    counter.start()
    running.wait()
    start = time.perf_counter()
    r = skidpad.run(s)                              # C++ controller: no Python during the run
    end = time.perf_counter()
    done.set()
    counter.join()
    assert r.status == "ok"
    during = [t for t in ticks if start < t < end]
    assert len(during) >= 0.3 * (end - start) / 0.0011, (len(during), end - start)


def test_errors_in_step_reach_the_caller():
    s = skidpad.Scenario.load(scenario("paper-straight"))

    class Broken(skidpad.Controller):
        def step(self, t, body, ref):
            if t > 0.5:
                raise RuntimeError("no more")
            return skidpad.Command((0.0, 0.0))

    class WrongType(skidpad.Controller):
        def step(self, t, body, ref):
            return (0.0, 0.0)

    class WrongLevel(skidpad.Controller):
        def step(self, t, body, ref):
            return skidpad.Command((1.0, 0.0), level="velocity")

    with pytest.raises(RuntimeError, match="no more"):
        skidpad.run(s, controller=Broken())
    with pytest.raises(TypeError, match="must return a skidpad.Command, not tuple"):
        skidpad.run(s, controller=WrongType())
    with pytest.raises(ValueError, match="other level"):
        skidpad.run(s, controller=WrongLevel())
    with pytest.raises(TypeError, match="defines step"):
        skidpad.run(s, controller=skidpad.Controller())
