// vmtc: --dump=cpp -m ExternalObjectOrder
// Objects are constructed in declaration order: a constructor may take the objects declared
// before it only.
model ExternalObjectOrder
  class Stock
    extends ExternalObject;
    function constructor
      input Real size;
      output Stock stock;
    external "C" stock = makeStock(size);
    end constructor;
    function destructor
      input Stock stock;
    external "C" freeStock(stock);
    end destructor;
  end Stock;
  class Cutter
    extends ExternalObject;
    function constructor
      input Stock stock;
      input Real diameter;
      output Cutter cutter;
    external "C" cutter = makeCutter(stock, diameter);
    end constructor;
    function destructor
      input Cutter cutter;
    external "C" freeCutter(cutter);
    end destructor;
  end Cutter;
  function force
    input Cutter cutter;
    input Real t;
    output Real f;
  external "C" f = cutterForce(cutter, t);
  end force;
  parameter Cutter cutter = Cutter(stock, 10);
  parameter Stock stock = Stock(100);
  Real f = force(cutter, time);
end ExternalObjectOrder;

// Result:
// codegen/external_object_order.mo:36:20: error[U002]: not supported by code generation yet: the constructor of 'cutter' uses the external object 'stock', which is declared after it (objects are constructed in declaration order)
//  36 |   parameter Cutter cutter = Cutter(stock, 10);
//     |                    ^~~~~~
// help: the model flattens and passes structural analysis (vmtc check); simulation of this feature comes later
// 1 error found
// exit: 1
// endResult
