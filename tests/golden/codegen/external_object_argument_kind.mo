// vmtc: --dump=cpp -m ExternalObjectArgumentKind
// An external object input takes an external object, not a number.
model ExternalObjectArgumentKind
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
  parameter Table t = Table("data.txt", 1);
  Real y = lookup(t, time);
  Real z = lookup(time, time);
end ExternalObjectArgumentKind;

// Result:
// codegen/external_object_argument_kind.mo:25:8: error[U002]: not supported by code generation yet: argument 1 of 'ExternalObjectArgumentKind.lookup' for its ExternalObjectArgumentKind.Table input 'table' (an external object input takes an external object, and only it does)
//  25 |   Real z = lookup(time, time);
//     |        ^
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
