// vmtc: --dump=cpp -m ExternalObjectArray
// Arrays of external objects are not supported.
model ExternalObjectArray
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
  parameter Table t[2] = {Table("a.txt", 1), Table("b.txt", 2)};
  Real y = lookup(t[1], time);
end ExternalObjectArray;

// Result:
// codegen/external_object_array.mo:23:19: error[U001]: not supported: arrays of external objects ('t')
//  23 |   parameter Table t[2] = {Table("a.txt", 1), Table("b.txt", 2)};
//     |                   ^
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
