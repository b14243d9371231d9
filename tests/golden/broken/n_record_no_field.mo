// vmtc: flatten -m RecordNoField
// A named argument of a record constructor that is not a field.
record Data
  parameter Real mass = 1;
end Data;

model RecordNoField
  parameter Data d = Data(mas = 2);
end RecordNoField;

// Result:
// broken/n_record_no_field.mo:8:27: error[N003]: record 'Data' has no field 'mas'
//  8 |   parameter Data d = Data(mas = 2);
//    |                           ^~~~~~~
// help: did you mean 'mass'?
// 1 error found
// exit: 1
// endResult
