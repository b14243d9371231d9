// vmtc: flatten -m InnerOuterDeep
// An outer reference resolved through two levels of instances to the nearest inner; a nearer inner
// in an intermediate instance hides the top-level one (MLS 5.4).
model Env
  parameter Real T = 300;
end Env;

model Probe
  outer Env env;
  Real t = env.T;
end Probe;

model Room
  inner Env env(T = 290);
  Probe p;
end Room;

model InnerOuterDeep
  inner Env env(T = 280);
  Probe outside;
  Room room;
end InnerOuterDeep;

// Result:
// class InnerOuterDeep
//   parameter Real env.T = 280;
//   Real outside.t = env.T;
//   parameter Real room.env.T = 290;
//   Real room.p.t = room.env.T;
// end InnerOuterDeep;
// exit: 0
// endResult
