// A multiply whose DSP has every register bypassed: its operand and product registers have
// a reset, which the SB_MAC16 cannot hold, so Yosys leaves them in logic cells and ties the
// DSP's clock to 0. tailor-bitgen check-routed must refuse it.
module combinational_dsp (
  input  wire clk,
  input  wire rst,
  input  wire din,
  output wire dout
);
  reg [31:0] shift;
  reg [15:0] a, b;
  reg [31:0] product;
  always @(posedge clk) shift <= {shift[30:0], din};
  always @(posedge clk) begin
    if (rst) begin
      a <= 16'd0;
      b <= 16'd0;
      product <= 32'd0;
    end else begin
      a <= shift[15:0];
      b <= shift[31:16];
      product <= a * b;
    end
  end
  assign dout = ^product;
endmodule
