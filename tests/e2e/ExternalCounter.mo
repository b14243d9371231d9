// An external object whose constructor and destructor log to a file (ExternalCounter.cpp), used in
// a state equation: der(x) = -rate(counter, time, x) = -k x. The call has no derivative
// annotation and depends on the state, so the model runs on the difference Jacobian.
model ExternalCounter
  class Counter
    extends ExternalObject;
    function constructor
      input String log;
      input Real rate;
      input Real failAt;
      output Counter counter;
    external "C" counter = vmt_test_counter_open(log, rate, failAt) annotation(Library = "vmt_test_counter");
    end constructor;
    function destructor
      input Counter counter;
    external "C" vmt_test_counter_close(counter) annotation(Library = "vmt_test_counter");
    end destructor;
  end Counter;

  function rate
    input Counter counter;
    input Real t;
    input Real x;
    output Real y;
  external "C" y = vmt_test_counter_rate(counter, t, x) annotation(Library = "vmt_test_counter");
  end rate;

  parameter String logFile = "ExternalCounter.log";
  parameter Real k = 2;
  parameter Real failAt = 0 "an external function error from this time on (0: never)";
  parameter Real assertAt = 0 "an assert failure from this time on (0: never)";
  parameter Counter counter = Counter(logFile, k, failAt);
  Real x(start = 1, fixed = true);
equation
  der(x) = -rate(counter, time, x);
  assert(assertAt <= 0 or time < assertAt, "assert failure requested");
end ExternalCounter;
