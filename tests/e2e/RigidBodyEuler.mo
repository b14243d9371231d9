model RigidBodyEuler
  "Rigid body rotation: the angular velocity w of a body with inertia J under a body-fixed
   torque-free motion, Euler's equations J*der(w) = -cross(w, J*w), written with array functions."
  function inertiaTimes
    input Real J[3, 3];
    input Real w[3];
    output Real Jw[3];
  algorithm
    Jw := J * w;
  end inertiaTimes;
  function eulerRate
    input Real J[3, 3];
    input Real w[3];
    output Real dw[3];
  protected
    Real h[3];
  algorithm
    h := inertiaTimes(J, w);
    dw := -cross(w, h);
    for i in 1:3 loop
      dw[i] := dw[i] / J[i, i];
    end for;
  end eulerRate;
  function kinetic
    input Real J[:, :];
    input Real w[size(J, 1)];
    output Real T;
  algorithm
    T := 0.5 * w * (J * w);
  end kinetic;
  parameter Real J[3, 3] = [2, 0, 0; 0, 3, 0; 0, 0, 4];
  Real w[3](start = {1, 0.1, 0.5}, each fixed = true);
  Real T = kinetic(J, w);
equation
  der(w) = eulerRate(J, w);
end RigidBodyEuler;
