within VMT.Control.Discrete;
block P "Sampled proportional controller: y = k*u at each sample, held in between"
  extends PartialDiscreteSISO;
  parameter Real k = 1 "gain";
equation
  when sample(startTime, Ts) then
    y = k*u;
  end when;
  annotation(Documentation(info = "<html><p>At <code>t = startTime + i*Ts</code>: <code>y = k*u</code>; <code>y</code> is held between samples.</p></html>"));
end P;
