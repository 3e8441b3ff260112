<!--
  The robotic fish of seed 001 in MuJoCo (paper, Fig. 7-8): dm_control's fish reduced to one axis.

  Body axis along world x, head at +x (upstream); the water tunnel's flow is `wind` along -x.
  Root: one slide joint along x. Tail link 1 (`tail1`) is turned by a position servo about the vertical axis;
  tail link 2 (`tail2`, the caudal fin) hangs on an unactuated hinge with a spring (the compliant part).
  Sizes are dm_control's fish.xml (suite/fish.xml), turned from its y axis to x; masses are those of water
  (geom density 1000 kg/m^3, a neutrally buoyant fish).

  The values below are placeholders for reading this file on its own: bioswim.robots.fish_mujoco.FishMujoco
  sets the timestep, water, drag, flow, servo and spring from its config (conf/robot/fish_mujoco.yaml) before it
  compiles, and then moves the water's added mass into the bodies' inertia (see that module's docstring).
-->
<mujoco model="fish_mujoco">
  <compiler angle="radian"/>

  <option timestep="0.002" integrator="implicitfast" density="1000" viscosity="0.001" wind="-0.06 0 0">
    <!-- neutrally buoyant and held in the horizontal plane: no gravity; nothing to touch: no contacts;
         a diverged state must stay diverged (NaN) for the caller to see, not be silently reset -->
    <flag gravity="disable" contact="disable" autoreset="disable"/>
  </option>

  <visual>
    <headlight ambient=".4 .4 .4" diffuse=".8 .8 .8" specular=".1 .1 .1"/>
    <global offwidth="800" offheight="400"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1=".1 .2 .3" rgb2=".2 .3 .4" width="300" height="300"
             mark="edge" markrgb=".2 .3 .4"/>
    <material name="grid" texture="grid" texrepeat="20 20" texuniform="true" reflectance="0"/>
    <material name="body" rgba=".9 .55 .2 1"/>
    <material name="fin" rgba=".9 .45 .15 .9"/>
  </asset>

  <default>
    <!-- every geom of the fish: water's density, MuJoCo's ellipsoid fluid model (its default coefficients here;
         FishMujoco sets each geom's drag terms to a slender-body estimate, `drag_model` in its config) -->
    <geom type="ellipsoid" density="1000" fluidshape="ellipsoid" contype="0" conaffinity="0" material="body"/>
  </default>

  <worldbody>
    <!-- the tunnel floor, for the eye only (world geoms feel no water and collide with nothing here) -->
    <geom name="floor" type="plane" pos="0 0 -.1" size="3 .5 .1" material="grid" fluidshape="none"/>
    <camera name="top" pos="0 0 .6" xyaxes="1 0 0 0 1 0" mode="trackcom"/>
    <camera name="side" pos="0 -.6 .05" xyaxes="1 0 0 0 0 1" mode="trackcom"/>

    <body name="torso">
      <joint name="root" type="slide" axis="1 0 0"/>
      <geom name="torso" size=".08 .01 .04"/>
      <body name="tail1" pos="-.08 0 0">
        <joint name="tail1" type="hinge" axis="0 0 1" damping=".06" armature="1e-4"/>
        <geom name="tail1" pos="-.01 0 0" size=".008 .001 .016" material="fin"/>
        <body name="tail2" pos="-.018 0 0">
          <joint name="tail2" type="hinge" axis="0 0 1" stiffness=".0025" damping="1e-5"/>
          <geom name="tail2" pos="-.02 0 0" size=".018 .001 .035" material="fin"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <!-- the servo: torque kp (command - angle), saturated at the stall torque; its back-EMF is tail1's damping -->
    <position name="servo" joint="tail1" kp="1.2" forcerange="-.35 .35" ctrlrange="-1.0472 1.0472"/>
  </actuator>
</mujoco>
