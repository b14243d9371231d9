within PartlyLib;
connector Fluid
  Real p;
  flow Real m_flow;
  stream Real h;
end Fluid;
