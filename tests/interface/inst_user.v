// A module that uses a core's generated instantiation include in every way the harnesses, the
// board top and the Icarus bench do: the inputs as its ports, the outputs as wires packed into
// one output, the instance by name; and once more with the core_ prefix. Lint-clean only if
// the include and the core agree on every port. Compile with -DCORE_INST='"<core>_inst.vh"'.
module inst_user (
  input  wire clk_i,  // clock
  input  wire rst_i,  // reset
`define TOPO_CORE_INPUT_PORTS
`include `CORE_INST
`define TOPO_CORE_PACKING
`include `CORE_INST
  output wire [`TOPO_CORE_OUTPUTS_BITS-1:0] outputs_o,  // the core's outputs, packed
  output wire [`TOPO_CORE_OUTPUTS_BITS-1:0] twin_o      // those of its twin (core_ wires)
);

`define TOPO_CORE_OUTPUT_WIRES
`include `CORE_INST
`include `CORE_INST
  assign outputs_o = `TOPO_CORE_OUTPUTS;

  // The twin: the same core through the core_-prefixed wires, driven from the same inputs.
  generate
    if (1) begin : g_twin
`define TOPO_CORE_PREFIXED_WIRES
`include `CORE_INST
      assign core_rst_i = rst_i;
      assign {`TOPO_CORE_PREFIXED_INPUTS} = {`TOPO_CORE_INPUTS};
`define TOPO_CORE_PREFIXED
`include `CORE_INST
      assign twin_o = {`TOPO_CORE_PREFIXED_OUTPUTS};
    end
  endgenerate

endmodule
