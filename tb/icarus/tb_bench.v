// Icarus Verilog bench for the generated veto core: replays a file of per-cycle inputs (one hex
// word per cycle, packed as topo-bench-cosim writes them) and prints a checksum of the outputs,
// so that the Verilator and Icarus runs of the same RTL can be compared and timed side by side.
// Compile with -DCORE=<module name> -DCYCLES=<number of words>.
`timescale 1ps/1ps
module tb_bench;
  reg         clk = 1'b0;
  reg  [127:0] stim [0:`CYCLES-1];
  reg  [127:0] w;
  reg  [63:0] checksum = 64'd0;
  integer     n;

  wire        decision_valid, accept, veto, az_stale;
  wire [18:0] decision_m1, decision_m2;

  // Packing, lowest bit first: m1_l1, m1_mc[19], m1_delay[4], m2_l1, m2_mc[19], m2_delay[4],
  // az_turn[16], az_valid, mode[2], rst, m1_mask[19], m2_mask[19], az_strobe, az_timeout[16].
  `CORE dut (
    .clk_i(clk), .rst_i(w[67]),
    .m1_l1_i(w[0]), .m1_mc_i(w[19:1]), .m1_delay_i(w[23:20]),
    .m2_l1_i(w[24]), .m2_mc_i(w[43:25]), .m2_delay_i(w[47:44]),
    .az_turn_i(w[63:48]), .az_valid_i(w[64]), .mode_i(w[66:65]),
    .m1_mask_i(w[86:68]), .m2_mask_i(w[105:87]), .az_strobe_i(w[106]),
    .az_timeout_i(w[122:107]),
    .decision_valid_o(decision_valid), .accept_o(accept), .veto_o(veto),
    .decision_m1_o(decision_m1), .decision_m2_o(decision_m2), .az_stale_o(az_stale));

  initial begin
    $readmemh(`STIM_FILE, stim);
    w = 128'd0;
    for (n = 0; n < `CYCLES; n = n + 1) begin
      w = stim[n];
      #1 clk = 1'b1;
      #1 checksum = checksum * 64'd31 +
                    {22'd0, az_stale, decision_valid, accept, veto, decision_m1, decision_m2};
      clk = 1'b0;
    end
    $display("checksum %h cycles %0d", checksum, `CYCLES);
    $finish;
  end
endmodule
