// Icarus Verilog bench for the generated veto core: replays a file of per-cycle inputs (one hex
// word per cycle, packed as topo-bench-cosim writes them) and prints a checksum of the outputs,
// so that the Verilator and Icarus runs of the same RTL can be compared and timed side by side.
// Compile with -DCORE=<module name> -DCYCLES=<number of words>.
`timescale 1ps/1ps
module tb_bench;
  reg         clk = 1'b0;
  reg  [191:0] stim [0:`CYCLES-1];
  reg  [191:0] w;
  reg  [63:0] checksum = 64'd0;
  integer     n;

  wire        decision_valid, accept, veto, az_stale;
  wire [18:0] decision_m1, decision_m2;

  // Packing, lowest bit first: m1_l1[2], m1_mc[38], m1_delay[4], m2_l1[2], m2_mc[38],
  // m2_delay[4], az_turn[16], az_valid, mode[2], rst, m1_mask[19], m2_mask[19], az_strobe,
  // az_timeout[16] (the trigger lines as the DDR input registers give them, {fall, rise}).
  `CORE dut (
    .clk_i(clk), .rst_i(w[107]),
    .m1_l1_i(w[1:0]), .m1_mc_i(w[39:2]), .m1_delay_i(w[43:40]),
    .m2_l1_i(w[45:44]), .m2_mc_i(w[83:46]), .m2_delay_i(w[87:84]),
    .az_turn_i(w[103:88]), .az_valid_i(w[104]), .mode_i(w[106:105]),
    .m1_mask_i(w[126:108]), .m2_mask_i(w[145:127]), .az_strobe_i(w[146]),
    .az_timeout_i(w[162:147]),
    .decision_valid_o(decision_valid), .accept_o(accept), .veto_o(veto),
    .decision_m1_o(decision_m1), .decision_m2_o(decision_m2), .az_stale_o(az_stale));

  initial begin
    $readmemh(`STIM_FILE, stim);
    w = 192'd0;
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
