// Saturating event counter of the board's slow-control block: counts up by one on every cycle
// with inc_i high, stops at all ones (never wraps), and returns to zero on clr_i.

module topo_veto_board_counter #(
  parameter int Width = 32  // counter width in bits
) (
  input  wire             clk_i,    // board clock
  input  wire             rst_i,    // synchronous reset, active high
  input  wire             clr_i,    // clear to zero (slow control); wins over inc_i
  input  wire             inc_i,    // count one event
  output wire [Width-1:0] count_o   // current count, saturated at 2^Width - 1
);

  reg  [Width-1:0] count_q;
  wire [Width-1:0] count_d;

  assign count_d = clr_i                          ? {Width{1'b0}} :
                   (inc_i && (count_q != {Width{1'b1}})) ? count_q + 1'b1 :
                   count_q;

  always @(posedge clk_i) begin
    if (rst_i) begin
      count_q <= {Width{1'b0}};
    end else begin
      count_q <= count_d;
    end
  end

  assign count_o = count_q;

endmodule
