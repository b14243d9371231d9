within VMT.CNC;
block ProgramInterpolatorWithContourError "CNC interpolator that also measures the contour error of the actual tool point, with its largest and RMS value so far"
  extends ProgramInterpolator;
  parameter Units.Time lookBack(min = 0) = 0.5 "how far behind the setpoint the tool point may lag (the interpolator's filters are added)";
  parameter Units.Time Ts_statistics(min = 0) = 1e-3 "sampling period of the statistics";
  Control.RealInput position[3](each unit = "m") "actual tool point in machine coordinates";
  Control.RealOutput contourError(unit = "m") "distance of the tool point from the programmed path";
  Control.RealOutput maxContourError(unit = "m", start = 0) "largest sampled contour error so far";
  Control.RealOutput rmsContourError(unit = "m", start = 0) "root mean square of the sampled contour error so far";
protected
  discrete Real sumOfSquares(start = 0, fixed = true) "sum of the squared samples, m2";
  discrete Integer samples(start = 0, fixed = true);
equation
  contourError = Interpolation.contourError(program, position[1], position[2], position[3], time, lookBack);
  when sample(0, Ts_statistics) then
    samples = pre(samples) + 1;
    sumOfSquares = pre(sumOfSquares) + contourError^2;
    maxContourError = max(pre(maxContourError), contourError);
    rmsContourError = sqrt(sumOfSquares / samples);
  end when;
  annotation(Documentation(info = "<html>
<p>The contour error is the distance of the actual tool point from the programmed path (not from
the setpoint: a point that lags along the path has none), searched among the blocks the
interpolator ran in the last <code>lookBack</code> plus its filter length
(<code>Interpolation.contourError</code>). The statistics are sampled every
<code>Ts_statistics</code>.</p>
</html>"));
end ProgramInterpolatorWithContourError;
