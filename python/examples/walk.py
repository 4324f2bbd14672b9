"""Walking ADAM from Python: the H-LIP of a library gait, a scenario in the closed loop
(metrics and log as numpy arrays), and the controller driven tick by tick in MuJoCo."""
import hzdhlip

# The bundled gait library and the H-LIP of its 0.5 m/s gait.
library = hzdhlip.load_gait_library(hzdhlip.data_dir() / "gaits" / "adam_library.yaml")
gait = library.interpolate(0.5)
hlip = hzdhlip.Hlip(z0=gait.z0, t_ssp=gait.period)
print(f"gait at vx = {gait.vx} m/s: period {gait.period} s, z0 {gait.z0:.3f} m")
print("H-LIP P1 orbit:", hlip.orbit_p1(gait.vx), "deadbeat gain:", hlip.deadbeat_gain())

# A scenario in the closed loop, as `hzdhlip sim forward_0p5.yaml --log log.csv` runs it.
setup = hzdhlip.SimSetup()  # the bundled ADAM, its gait library and controller settings
metrics, log = hzdhlip.simulate(setup, hzdhlip.data_dir() / "scenarios" / "forward_0p5.yaml")
print(f"forward_0p5: fell {metrics['fell']}, {metrics['steps']} steps, vx_rmse {metrics['vx_rmse']:.3f} m/s, "
      f"{len(log['t'])} log rows, mean COM vx {log['com_vx'][log['t'] > 4].mean():.3f} m/s")
assert not metrics["fell"]

# The controller in your own loop: state in, torques out, here on a bare MuJoCo simulation.
robot = hzdhlip.Robot()
controller = hzdhlip.Controller(robot, library)
sim = hzdhlip.MujocoSim(robot)
in_place = library.interpolate(0.0)
sim.set_state(in_place.q[0], in_place.qd[0])  # on the walking-in-place orbit, just after touchdown
state = hzdhlip.RobotState(sim.time, *sim.state())
controller.reset(state)
command = hzdhlip.Command(vx=0.3)
while sim.time < 2.0:
    state.t = sim.time
    state.q[:], state.qd[:] = sim.state()
    sim.step(controller.update(state, command))
print(f"controller loop: {controller.status['steps']} steps in {sim.time:.2f} s, "
      f"torso at x = {sim.body_position('torso')[0]:.3f} m")
assert controller.status["steps"] > 0 and sim.body_position("torso")[2] > 0.5
