// vmtc: --dump=cpp -m ExternalObjectVariableArgument
// A constructor runs once before the run: its arguments cannot depend on variables (the parameter
// binding rule of the front end).
model ExternalObjectVariableArgument
  class Table
    extends ExternalObject;
    function constructor
      input String fileName;
      input Real scale;
      output Table table;
    external "C" table = openTable(fileName, scale) annotation(Library = "table");
    end constructor;
    function destructor
      input Table table;
    external "C" closeTable(table) annotation(Library = "table");
    end destructor;
  end Table;
  function lookup
    input Table table;
    input Real u;
    output Real y;
  external "C" y = tableLookup(table, u) annotation(Library = "table");
  end lookup;
  Real x(start = 1, fixed = true);
  parameter Table t = Table("data.txt", x);
equation
  der(x) = -lookup(t, x);
end ExternalObjectVariableArgument;

// Result:
// codegen/external_object_variable_argument.mo:25:23: error[T022]: parameter 't' depends on 'x', which changes during simulation
//  25 |   parameter Table t = Table("data.txt", x);
//     |                       ^~~~~~~~~~~~~~~~~~~~
// help: a parameter's value may use only parameters and constants (MLS 3.8)
// 1 error found
// exit: 1
// endResult
