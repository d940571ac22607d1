<!-- HalfCheetah for HalfCheetahBulletEnv-v0: the morphology, sizes, joint ranges and friction of
     PyBullet's half_cheetah. Each leg capsule is placed by its centre and an angle about y; as in
     PyBullet's import, such a body's centre of mass is its origin (the joint), not the capsule's
     centre. Both feet weigh 10 kg (PyBullet's file sets <inertial mass="10"/> on them; here with the
     pos="0 0 0" MuJoCo requires, their body origins, where PyBullet puts their COMs); the other
     masses follow from the capsules (1000 kg/m3). Joint stiffness and damping of the MuJoCo model
     are not simulated (PyBullet ignores them). Motor gears are PyBullet's power 0.90 x power_coef.
     limited and ctrllimited are explicit, so MuJoCo (with or without autolimits) and our loader
     (PyBullet's rules) read the same limits. -->
<mujoco model="half_cheetah">
  <compiler angle="radian" coordinate="local" inertiafromgeom="true"/>
  <default>
    <joint limited="true" armature="0.1" damping="0.01"/>
    <geom type="capsule" friction="0.8 0.1 0.1" contype="1" conaffinity="0" condim="3"/>
    <motor ctrllimited="true" ctrlrange="-1 1"/>
  </default>
  <worldbody>
    <body name="torso" pos="0 0 0.7">
      <joint name="rootx" type="slide" axis="1 0 0" limited="false"/>
      <joint name="rootz" type="slide" axis="0 0 1" limited="false"/>
      <joint name="rooty" type="hinge" axis="0 1 0" limited="false"/>
      <geom name="torso" fromto="-0.5 0 0  0.5 0 0" size="0.046"/>
      <geom name="head" pos="0.6 0 0.1" axisangle="0 1 0 0.87" size="0.046 0.15"/>
      <body name="bthigh" pos="-0.5 0 0">
        <joint name="bthigh" axis="0 1 0" range="-0.52 1.05" stiffness="240" damping="6"/>
        <geom name="bthigh" pos="0.1 0 -0.13" axisangle="0 1 0 -3.8" size="0.046 0.145"/>
        <body name="bshin" pos="0.16 0 -0.25">
          <joint name="bshin" axis="0 1 0" range="-0.785 0.785" stiffness="180" damping="4.5"/>
          <geom name="bshin" pos="-0.14 0 -0.07" axisangle="0 1 0 -2.03" size="0.046 0.15"/>
          <body name="bfoot" pos="-0.28 0 -0.14">
            <joint name="bfoot" axis="0 1 0" range="-0.4 0.785" stiffness="120" damping="3"/>
            <geom name="bfoot" pos="0.03 0 -0.097" axisangle="0 1 0 -0.27" size="0.046 0.094"/>
            <inertial pos="0 0 0" mass="10"/>
          </body>
        </body>
      </body>
      <body name="fthigh" pos="0.5 0 0">
        <joint name="fthigh" axis="0 1 0" range="-1.5 0.8" stiffness="180" damping="4.5"/>
        <geom name="fthigh" pos="-0.07 0 -0.12" axisangle="0 1 0 0.52" size="0.046 0.133"/>
        <body name="fshin" pos="-0.14 0 -0.24">
          <joint name="fshin" axis="0 1 0" range="-1.2 1.1" stiffness="120" damping="3"/>
          <geom name="fshin" pos="0.065 0 -0.09" axisangle="0 1 0 -0.6" size="0.046 0.106"/>
          <body name="ffoot" pos="0.13 0 -0.18">
            <joint name="ffoot" axis="0 1 0" range="-3.1 -0.3" stiffness="60" damping="1.5"/>
            <geom name="ffoot" pos="0.045 0 -0.07" axisangle="0 1 0 -0.6" size="0.046 0.07"/>
            <inertial pos="0 0 0" mass="10"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="bthigh" gear="108"/>
    <motor joint="bshin" gear="81"/>
    <motor joint="bfoot" gear="54"/>
    <motor joint="fthigh" gear="126"/>
    <motor joint="fshin" gear="54"/>
    <motor joint="ffoot" gear="27"/>
  </actuator>
</mujoco>
