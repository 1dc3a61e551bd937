// Icarus Verilog bench for the generated veto core: replays a file of per-cycle inputs (one hex
// word per cycle, packed as topo-bench-cosim writes them) and prints a checksum of the outputs,
// so that the Verilator and Icarus runs of the same RTL can be compared and timed side by side.
// Compile with -DCORE_INST='"<core>_inst.vh"' (the core's generated instantiation, in rtl/:
// with -I rtl), -DCYCLES=<number of words> and -DSTIM_FILE='"<file>"'.
`timescale 1ps/1ps
module tb_bench;
  reg          clk_i = 1'b0;
  reg  [191:0] stim [0:`CYCLES-1];
  reg  [191:0] w;
  reg  [63:0]  checksum = 64'd0;
  integer      n;

  // The core's ports, all from its generated include: no port is named here.
`define TOPO_CORE_PACKING
`include `CORE_INST
`define TOPO_CORE_INPUT_WIRES
`include `CORE_INST
`define TOPO_CORE_OUTPUT_WIRES
`include `CORE_INST
  wire         rst_i;

  // Packing, lowest bit first: every input but clk_i and rst_i in port order (the trigger
  // lines as the DDR input registers give them, {fall, rise}), then rst_i.
  assign {rst_i, `TOPO_CORE_INPUTS} = w[`TOPO_CORE_INPUTS_BITS:0];

`include `CORE_INST

  initial begin
    $readmemh(`STIM_FILE, stim);
    w = 192'd0;
    for (n = 0; n < `CYCLES; n = n + 1) begin
      w = stim[n];
      #1 clk_i = 1'b1;
      // The outputs in port order, the first in bit 0.
      #1 checksum = checksum * 64'd31 +
                    {{(64 - `TOPO_CORE_OUTPUTS_BITS){1'b0}}, `TOPO_CORE_OUTPUTS};
      clk_i = 1'b0;
    end
    $display("checksum %h cycles %0d", checksum, `CYCLES);
    $finish;
  end
endmodule
