// vmtc: --dump=cpp -m ExternalObjectBinding
// An external object is made by a call of its constructor; another object as its value is not
// supported.
model ExternalObjectBinding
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
  parameter Table copy = t;
  Real y = lookup(copy, time);
end ExternalObjectBinding;

// Result:
// codegen/external_object_binding.mo:25:26: error[U001]: not supported: the external object 'copy' needs a binding 'ExternalObjectBinding.Table(...)' with positional arguments (a call of its constructor)
//  25 |   parameter Table copy = t;
//     |                          ^
// help: structural analysis is a narrower subset for now; see docs/architecture.md
// 1 error found
// exit: 1
// endResult
