// vmtc: flatten -m RecordArray
// An array of records: one set of field variables per element, non-each modifications split by
// index; fields are accessed with subscripts.
record Axis
  parameter Real gain = 1;
  parameter Integer id = 0;
end Axis;

model RecordArray
  parameter Axis axes[2](gain = {10, 20}, id = {1, 2});
  Real total = axes[1].gain + axes[2].gain;
end RecordArray;

// Result:
// class RecordArray
//   parameter Real axes[1].gain = 10;
//   parameter Integer axes[1].id = 1;
//   parameter Real axes[2].gain = 20;
//   parameter Integer axes[2].id = 2;
//   Real total = axes[1].gain + axes[2].gain;
// end RecordArray;
// exit: 0
// endResult
