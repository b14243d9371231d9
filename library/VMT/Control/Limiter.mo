within VMT.Control;
block Limiter "Limit a signal to the range [uMin, uMax]"
  extends SISO;
  parameter Real uMax = 1 "upper limit";
  parameter Real uMin = -uMax "lower limit";
equation
  assert(uMax >= uMin, "Limiter: uMax must not be smaller than uMin");
  y = if u > uMax then uMax elseif u < uMin then uMin else u;
  annotation(Documentation(info = "<html><p><code>y = min(max(u, uMin), uMax)</code>, written as an if-expression so that a simulator sees the switching points as events.</p></html>"));
end Limiter;
