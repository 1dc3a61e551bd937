// Simulation smoke test of the board top (Icarus Verilog): reset, slow-control writes, one
// accepted and one vetoed coincidence, the veto line, and the counters read back. Which pair
// the tables veto is decided by the test's arguments (+VETO_M1, +VETO_M2, +KEEP_M2: macrocells
// taken from `topo-tables dump` by the CMake test), not typed in here.
`timescale 1ns / 1ps

module board_smoke_tb;

  reg         clk = 1'b0;
  reg         rst_n = 1'b0;
  reg         m1_l1 = 1'b0;
  reg  [18:0] m1_mc = 19'h0;
  reg         m2_l1 = 1'b0;
  reg  [18:0] m2_mc = 19'h0;
  wire        veto;
  reg  [6:0]  addr = 7'h0;
  reg         we = 1'b0;
  reg  [31:0] wdata = 32'h0;
  wire [31:0] rdata;
  integer     errors = 0;
  integer     veto_m1, veto_m2, keep_m2, az_turn;
  reg         saw_veto;

  always #2.5 clk = ~clk;  // 200 MHz

  topo_veto_board dut (
    .clk_i       (clk),
    .rst_ni      (rst_n),
    .m1_l1_i     (m1_l1),
    .m1_mc_i     (m1_mc),
    .m2_l1_i     (m2_l1),
    .m2_mc_i     (m2_mc),
    .veto_o      (veto),
    .reg_addr_i  (addr),
    .reg_we_i    (we),
    .reg_wdata_i (wdata),
    .reg_rdata_o (rdata)
  );

  task write_reg(input [6:0] a, input [31:0] d);
    begin
      @(negedge clk);
      addr = a; wdata = d; we = 1'b1;
      @(negedge clk);
      we = 1'b0;
    end
  endtask

  // The board's read pipeline: reg_rdata_o answers the address of ReadLatency cycles earlier.
  localparam integer ReadLatency = 5;

  task expect_reg(input [6:0] a, input [31:0] want, input [8*24-1:0] what);
    begin
      @(negedge clk);
      addr = a;
      repeat (ReadLatency) @(negedge clk);
      if (rdata !== want) begin
        $display("FAIL: %0s (reg 0x%02h) = %0d, expected %0d", what, a, rdata, want);
        errors = errors + 1;
      end
    end
  endtask

  // A coincidence: both L1 lines and the given macrocells high for 30 ns, then 300 ns quiet.
  task coincidence(input integer mc1, input integer mc2);
    begin
      @(negedge clk);
      m1_l1 = 1'b1; m2_l1 = 1'b1;
      m1_mc = 19'h1 << mc1; m2_mc = 19'h1 << mc2;
      #30;
      m1_l1 = 1'b0; m2_l1 = 1'b0; m1_mc = 19'h0; m2_mc = 19'h0;
      saw_veto = 1'b0;
      repeat (60) begin
        @(posedge clk);
        if (veto) saw_veto = 1'b1;
      end
    end
  endtask

  initial begin
    if (!$value$plusargs("VETO_M1=%d", veto_m1) || !$value$plusargs("VETO_M2=%d", veto_m2) ||
        !$value$plusargs("KEEP_M2=%d", keep_m2) || !$value$plusargs("AZ_TURN=%d", az_turn)) begin
      $display("FAIL: +VETO_M1, +VETO_M2, +KEEP_M2 and +AZ_TURN are required");
      $finish;
    end
    repeat (4) @(posedge clk);
    rst_n = 1'b1;
    repeat (4) @(posedge clk);
    expect_reg(7'h0b, 32'd1000, "AZ_TIMEOUT after reset");
    expect_reg(7'h00, 32'd0, "AZ after reset");

    // Fail open after reset: az_valid is 0, so the vetoing pair is accepted.
    coincidence(veto_m1, veto_m2);
    if (saw_veto) begin
      $display("FAIL: veto before the Az was written (board must fail open)");
      errors = errors + 1;
    end

    write_reg(7'h00, (32'h1 << 16) | az_turn);   // Az, valid
    write_reg(7'h01, 32'd0);                     // mode: Az tables
    expect_reg(7'h00, (32'h1 << 16) | az_turn, "AZ");

    coincidence(veto_m1, keep_m2);
    if (saw_veto) begin
      $display("FAIL: veto on a pair the table selects");
      errors = errors + 1;
    end
    coincidence(veto_m1, veto_m2);
    if (!saw_veto) begin
      $display("FAIL: no veto on a pair the table does not select");
      errors = errors + 1;
    end

    expect_reg(7'h04, 32'd3, "PAIRS");
    expect_reg(7'h05, 32'd2, "ACCEPTED");
    expect_reg(7'h06, 32'd1, "VETOED");
    expect_reg(7'h07, 32'h1 << veto_m1, "LAST_M1");
    expect_reg(7'h08, 32'h1 << veto_m2, "LAST_M2");
    expect_reg(7'h20 + veto_m1, 32'd3, "MAGIC-I macrocell count");
    expect_reg(7'h40 + veto_m2, 32'd2, "MAGIC-II macrocell count");
    write_reg(7'h03, 32'd1);                     // clear the counters
    expect_reg(7'h04, 32'd0, "PAIRS after clear");

    if (errors == 0) $display("PASS: board smoke test");
    else $display("FAIL: %0d errors", errors);
    $finish;
  end

endmodule
