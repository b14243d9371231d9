model SCurveCases "VMT.CNC.SCurveSetpoint in all four branches of its segment-time formulas"
  VMT.CNC.SCurveSetpoint cruise(L = 0.5, V = 1, A = 10, J = 200, s_start = 0, startTime = 0.02) "both limits reached and a cruise phase";
  VMT.CNC.SCurveSetpoint flagship(L = 0.1, V = 1, A = 10, J = 200, s_start = 0, startTime = 0.02) "the FastAxisMove move: no cruise, A reached";
  VMT.CNC.SCurveSetpoint lowJerk(L = 0.05, V = 0.2, A = 10, J = 200, s_start = 0.01, startTime = 0.0) "V*J < A^2: A never reached, cruise";
  VMT.CNC.SCurveSetpoint short(L = -0.01, V = 1, A = 10, J = 200, s_start = 0.2, startTime = 0.05) "very short negative move: neither V nor A reached";
  output Real cruise_s, cruise_v, cruise_a, cruise_Tj, cruise_Ta, cruise_Tv, cruise_T, cruise_Vr, cruise_Ar;
  output Real flagship_s, flagship_v, flagship_a, flagship_Tj, flagship_Ta, flagship_Tv, flagship_T, flagship_Vr, flagship_Ar;
  output Real lowJerk_s, lowJerk_v, lowJerk_a, lowJerk_Tj, lowJerk_Ta, lowJerk_Tv, lowJerk_T, lowJerk_Vr, lowJerk_Ar;
  output Real short_s, short_v, short_a, short_Tj, short_Ta, short_Tv, short_T, short_Vr, short_Ar;
equation
  cruise_s = cruise.s; cruise_v = cruise.v; cruise_a = cruise.a;
  cruise_Tj = cruise.Tj; cruise_Ta = cruise.Ta; cruise_Tv = cruise.Tv; cruise_T = cruise.T; cruise_Vr = cruise.Vr; cruise_Ar = cruise.Ar;
  flagship_s = flagship.s; flagship_v = flagship.v; flagship_a = flagship.a;
  flagship_Tj = flagship.Tj; flagship_Ta = flagship.Ta; flagship_Tv = flagship.Tv; flagship_T = flagship.T; flagship_Vr = flagship.Vr; flagship_Ar = flagship.Ar;
  lowJerk_s = lowJerk.s; lowJerk_v = lowJerk.v; lowJerk_a = lowJerk.a;
  lowJerk_Tj = lowJerk.Tj; lowJerk_Ta = lowJerk.Ta; lowJerk_Tv = lowJerk.Tv; lowJerk_T = lowJerk.T; lowJerk_Vr = lowJerk.Vr; lowJerk_Ar = lowJerk.Ar;
  short_s = short.s; short_v = short.v; short_a = short.a;
  short_Tj = short.Tj; short_Ta = short.Ta; short_Tv = short.Tv; short_T = short.T; short_Vr = short.Vr; short_Ar = short.Ar;
  annotation(experiment(StartTime = 0, StopTime = 0.8, Interval = 5e-4, Tolerance = 1e-9));
end SCurveCases;
