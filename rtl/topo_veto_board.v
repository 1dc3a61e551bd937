// Topo-trigger veto board: the vendor-neutral top level around the generated 200 MHz core.
// Hand-written (not generated); vendor specifics (clock primitives, pins) live in
// rtl/board_examples/.
//
// - The asynchronous trigger inputs (2 x 19 macrocell lines, 2 L1 lines) go straight to the
//   core, whose two-flop synchronizers (m1_sync1_q/m1_sync2_q, m2_...) are the only ones on
//   these lines: the co-simulated design is the one on the board.
// - The external reset (asynchronous, active low) is synchronized here: asserted at once,
//   released two clock edges after rst_ni rises; the core gets it as its synchronous reset.
// - A slow-control register block on a simple synchronous bus in the clk_i domain (a bridge
//   from UART, SPI or the experiment's bus sits in front of it, outside this file). After reset
//   az_valid is 0, so the board fails open (never vetoes) until the Az is written.
//
// Register map (word addresses; 32-bit data; unused bits read 0):
//   0x00 AZ         rw  [15:0] az_turn (fraction of a turn), [16] az_valid
//   0x01 MODE       rw  [1:0] mode: 0 Az tables, 1 ring, 2 bypass, 3 reserved = bypass
//   0x02 DELAY      rw  [3:0] MAGIC-I input delay, [7:4] MAGIC-II input delay (cycles)
//   0x03 CLEAR      wo  write bit 0 = 1: clear every counter (reads 0)
//   0x04 PAIRS      ro  decided pairs                      (32-bit, saturating)
//   0x05 ACCEPTED   ro  accepted pairs                     (32-bit, saturating)
//   0x06 VETOED     ro  vetoed pairs                       (32-bit, saturating)
//   0x07 LAST_M1    ro  [18:0] MAGIC-I pattern of the last decided pair
//   0x08 LAST_M2    ro  [18:0] MAGIC-II pattern of the last decided pair
//   0x09 MASK_M1    rw  [18:0] MAGIC-I macrocells left out of every pattern (a stuck channel)
//   0x0a MASK_M2    rw  [18:0] MAGIC-II macrocells left out of every pattern
//   0x0b AZ_TIMEOUT rw  [15:0] fail open when AZ was not written for this many ms (0: never);
//                       1000 after reset
//   0x0c STATUS     ro  [0] az_stale: AZ older than AZ_TIMEOUT, the board does not veto
//   0x20 + i        ro  decided pairs with MAGIC-I macrocell i in the capture, i = 0..18
//   0x40 + i        ro  decided pairs with MAGIC-II macrocell i in the capture (16-bit each,
//                       saturating)

module topo_veto_board (
  input  wire        clk_i,         // board clock, 200 MHz (from a PLL, see board_examples/)
  input  wire        rst_ni,        // external reset, asynchronous, active low
  input  wire        m1_l1_i,       // MAGIC-I L1 trigger line (asynchronous)
  input  wire [18:0] m1_mc_i,       // MAGIC-I macrocell lines (asynchronous)
  input  wire        m2_l1_i,       // MAGIC-II L1 trigger line (asynchronous)
  input  wire [18:0] m2_mc_i,       // MAGIC-II macrocell lines (asynchronous)
  output wire        veto_o,        // veto line to the prescaler
  input  wire [6:0]  reg_addr_i,    // slow control: word address
  input  wire        reg_we_i,      // slow control: write reg_wdata_i to reg_addr_i this cycle
  input  wire [31:0] reg_wdata_i,   // slow control: write data
  output wire [31:0] reg_rdata_o    // slow control: read data of reg_addr_i, one cycle later
);

  localparam int NumMc = 19;  // macrocells per camera
  localparam logic [4:0] NumMcIdx = 5'd19;  // the same, as a register index

  // --- Reset synchronizer: asynchronous assertion, synchronous release -------------------
  reg [1:0] rst_sync_q;  // shifts in ones after rst_ni rises
  always @(posedge clk_i or negedge rst_ni) begin
    if (!rst_ni) begin
      rst_sync_q <= 2'b00;
    end else begin
      rst_sync_q <= {rst_sync_q[0], 1'b1};
    end
  end
  wire rst = ~rst_sync_q[1];  // synchronous, active-high reset of everything below

  // --- Slow-control registers -----------------------------------------------------------
  reg  [15:0] az_turn_q;    // pointing Az, fraction of a turn
  reg         az_valid_q;   // az_turn_q is current
  reg  [1:0]  mode_q;       // decision mode
  reg  [3:0]  m1_delay_q;   // MAGIC-I input delay, cycles
  reg  [3:0]  m2_delay_q;   // MAGIC-II input delay, cycles
  reg  [18:0] m1_mask_q;    // MAGIC-I macrocells left out
  reg  [18:0] m2_mask_q;    // MAGIC-II macrocells left out
  reg  [15:0] az_timeout_q; // Az age limit, ms
  reg         az_strobe_q;  // AZ was written in the previous cycle (with az_turn_q new)
  localparam logic [15:0] AzTimeoutResetMs = 16'd1000;  // drive reports come far more often
  wire        wr_az    = reg_we_i && (reg_addr_i == 7'h00);
  wire        wr_mode  = reg_we_i && (reg_addr_i == 7'h01);
  wire        wr_delay = reg_we_i && (reg_addr_i == 7'h02);
  wire        wr_mask1 = reg_we_i && (reg_addr_i == 7'h09);
  wire        wr_mask2 = reg_we_i && (reg_addr_i == 7'h0a);
  wire        wr_tmo   = reg_we_i && (reg_addr_i == 7'h0b);
  wire        clr      = reg_we_i && (reg_addr_i == 7'h03) && reg_wdata_i[0];

  always @(posedge clk_i) begin
    if (rst) begin
      az_turn_q  <= 16'h0;
      az_valid_q <= 1'b0;
      mode_q     <= 2'd0;
      m1_delay_q <= 4'd0;
      m2_delay_q <= 4'd0;
      m1_mask_q  <= 19'h0;
      m2_mask_q  <= 19'h0;
      az_timeout_q <= AzTimeoutResetMs;
      az_strobe_q  <= 1'b0;
    end else begin
      az_strobe_q <= wr_az;
      if (wr_mask1) begin
        m1_mask_q <= reg_wdata_i[18:0];
      end
      if (wr_mask2) begin
        m2_mask_q <= reg_wdata_i[18:0];
      end
      if (wr_tmo) begin
        az_timeout_q <= reg_wdata_i[15:0];
      end
      if (wr_az) begin
        az_turn_q  <= reg_wdata_i[15:0];
        az_valid_q <= reg_wdata_i[16];
      end
      if (wr_mode) begin
        mode_q <= reg_wdata_i[1:0];
      end
      if (wr_delay) begin
        m1_delay_q <= reg_wdata_i[3:0];
        m2_delay_q <= reg_wdata_i[7:4];
      end
    end
  end

  // Write-data bits that no register holds (the bus is 32 bits wide).
  wire unused_wdata = ^reg_wdata_i[31:17];

  // --- The core ---------------------------------------------------------------------------
  wire        decision_valid;
  wire        accept;
  wire [18:0] decision_m1;
  wire [18:0] decision_m2;
  wire        az_stale;

  topo_veto_core_200mhz u_core (
    .clk_i            (clk_i),
    .rst_i            (rst),
    .m1_l1_i          (m1_l1_i),
    .m1_mc_i          (m1_mc_i),
    .m1_delay_i       (m1_delay_q),
    .m2_l1_i          (m2_l1_i),
    .m2_mc_i          (m2_mc_i),
    .m2_delay_i       (m2_delay_q),
    .az_turn_i        (az_turn_q),
    .az_valid_i       (az_valid_q),
    .mode_i           (mode_q),
    .m1_mask_i        (m1_mask_q),
    .m2_mask_i        (m2_mask_q),
    .az_strobe_i      (az_strobe_q),
    .az_timeout_i     (az_timeout_q),
    .decision_valid_o (decision_valid),
    .accept_o         (accept),
    .veto_o           (veto_o),
    .decision_m1_o    (decision_m1),
    .decision_m2_o    (decision_m2),
    .az_stale_o       (az_stale)
  );

  // --- Counters and captures --------------------------------------------------------------
  wire [31:0] pairs_count;
  wire [31:0] accepted_count;
  wire [31:0] vetoed_count;

  topo_veto_board_counter #(.Width(32)) u_pairs (
    .clk_i (clk_i), .rst_i (rst), .clr_i (clr), .inc_i (decision_valid), .count_o (pairs_count)
  );
  topo_veto_board_counter #(.Width(32)) u_accepted (
    .clk_i (clk_i), .rst_i (rst), .clr_i (clr), .inc_i (decision_valid & accept),
    .count_o (accepted_count)
  );
  topo_veto_board_counter #(.Width(32)) u_vetoed (
    .clk_i (clk_i), .rst_i (rst), .clr_i (clr), .inc_i (decision_valid & ~accept),
    .count_o (vetoed_count)
  );

  wire [16*NumMc-1:0] m1_mc_count;  // per-macrocell capture counts, 16 bits each
  wire [16*NumMc-1:0] m2_mc_count;
  genvar i;
  generate
    for (i = 0; i < NumMc; i = i + 1) begin : g_mc_count
      topo_veto_board_counter #(.Width(16)) u_m1 (
        .clk_i (clk_i), .rst_i (rst), .clr_i (clr), .inc_i (decision_valid & decision_m1[i]),
        .count_o (m1_mc_count[16*i +: 16])
      );
      topo_veto_board_counter #(.Width(16)) u_m2 (
        .clk_i (clk_i), .rst_i (rst), .clr_i (clr), .inc_i (decision_valid & decision_m2[i]),
        .count_o (m2_mc_count[16*i +: 16])
      );
    end
  endgenerate

  reg [18:0] last_m1_q;  // patterns of the last decided pair
  reg [18:0] last_m2_q;
  always @(posedge clk_i) begin
    if (rst || clr) begin
      last_m1_q <= 19'h0;
      last_m2_q <= 19'h0;
    end else if (decision_valid) begin
      last_m1_q <= decision_m1;
      last_m2_q <= decision_m2;
    end
  end

  // --- Read mux (registered) --------------------------------------------------------------
  reg  [31:0] rdata_q;
  reg  [31:0] rdata_d;
  wire [4:0]  mc_index = reg_addr_i[4:0];
  always @(*) begin
    rdata_d = 32'h0;
    case (reg_addr_i)
      7'h00: rdata_d = {15'h0, az_valid_q, az_turn_q};
      7'h01: rdata_d = {30'h0, mode_q};
      7'h02: rdata_d = {24'h0, m2_delay_q, m1_delay_q};
      7'h04: rdata_d = pairs_count;
      7'h05: rdata_d = accepted_count;
      7'h06: rdata_d = vetoed_count;
      7'h07: rdata_d = {13'h0, last_m1_q};
      7'h08: rdata_d = {13'h0, last_m2_q};
      7'h09: rdata_d = {13'h0, m1_mask_q};
      7'h0a: rdata_d = {13'h0, m2_mask_q};
      7'h0b: rdata_d = {16'h0, az_timeout_q};
      7'h0c: rdata_d = {31'h0, az_stale};
      default: begin
        if (reg_addr_i[6:5] == 2'b01 && mc_index < NumMcIdx) begin
          rdata_d = {16'h0, m1_mc_count[16*mc_index +: 16]};
        end else if (reg_addr_i[6:5] == 2'b10 && mc_index < NumMcIdx) begin
          rdata_d = {16'h0, m2_mc_count[16*mc_index +: 16]};
        end
      end
    endcase
  end

  always @(posedge clk_i) begin
    if (rst) begin
      rdata_q <= 32'h0;
    end else begin
      rdata_q <= rdata_d;
    end
  end

  assign reg_rdata_o = rdata_q;

endmodule
