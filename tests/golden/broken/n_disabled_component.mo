// vmtc: flatten -m DisabledComponent
// An ordinary equation that uses a component whose condition is false (MLS 4.4.5).
model Sensor
  Real y = time;
end Sensor;

model DisabledComponent
  parameter Boolean use = false;
  Sensor s if use;
  Real z;
equation
  z = s.y;
end DisabledComponent;

// Result:
// broken/n_disabled_component.mo:12:7: error[N005]: 's' is a conditional component that is disabled
//  12 |   z = s.y;
//     |       ^~~
// help: use it only where its condition holds
// 1 error found
// exit: 1
// endResult
