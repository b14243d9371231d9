// vmtc: flatten -m EndName
// 'end' must repeat the class name (MLS 4.5.1).
model EndName
  Real x = 1;
end EndNme;

// Result:
// broken/p_end_name_mismatch.mo:5:5: error[P002]: class 'EndName' ends with 'end EndNme'
//  5 | end EndNme;
//    |     ^~~~~~
// help: write 'end EndName;'
// 1 error found
// exit: 1
// endResult
