// vmtc: --dump=cpp -m ExternalObjectArrayArgument
// Constructor arguments are scalars or Strings: an array argument is not supported.
model ExternalObjectArrayArgument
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
  parameter Real scales[2] = {1, 2};
  parameter Table t = Table("data.txt", scales);
  Real y = lookup(t, time);
end ExternalObjectArrayArgument;

// Result:
// codegen/external_object_array_argument.mo:24:41: error[U001]: not supported: the array argument 'scales' of an external object constructor
//  24 |   parameter Table t = Table("data.txt", scales);
//     |                                         ^~~~~~
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
