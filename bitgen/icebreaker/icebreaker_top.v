// iCEBreaker (iCE40UP5K-SG48) board glue around the emitted board core: PLL, reset, pins.
//
// Hand-written because it is board glue only: the PLL primitive, a power-on reset held until
// the PLL locks, and the mapping of the core's ports to the FTDI UART, the 12-bit DVI PMOD on
// PMOD1A/1B and the LEDs. Everything with behaviour is in display_board_c25, emitted by
// `tailor-gen emit display_board` from board/display_board.hpp.
//
// Clock: 12 MHz in; PLL 12 * 67 / 32 = 25.125 MHz, the pixel clock and the only clock
// (640x480 at 59.8 Hz; the standard's 25.175 MHz is 0.2% away). The DVI clock pin is the
// clock through a DDR output, inverted, so the PMOD latches each pixel half a cycle after it
// changes. Under Verilator the PLL is bypassed: the testbench drives CLK at the pixel clock.
`default_nettype none

module icebreaker_top (
  input  wire       CLK,
  input  wire       RX,
  output wire       TX,
  output wire       LEDR_N,
  output wire       LEDG_N,
  output wire       dvi_clk,
  output wire       dvi_de,
  output wire       dvi_hsync,
  output wire       dvi_vsync,
  output wire [3:0] dvi_r,
  output wire [3:0] dvi_g,
  output wire [3:0] dvi_b
);

  wire clk;
  wire locked;
`ifdef VERILATOR
  assign clk = CLK;
  assign locked = 1'b1;
`else
  SB_PLL40_PAD #(
    .FEEDBACK_PATH("SIMPLE"),
    .DIVR(4'd0),         // 12 MHz reference
    .DIVF(7'd66),        // VCO 12 * 67 = 804 MHz
    .DIVQ(3'd5),         // 804 / 32 = 25.125 MHz
    .FILTER_RANGE(3'd1)
  ) pll (
    .PACKAGEPIN(CLK),
    .PLLOUTGLOBAL(clk),
    .RESETB(1'b1),
    .BYPASS(1'b0),
    .LOCK(locked)
  );
`endif

  // Power-on reset: held for 15 cycles after the PLL locks.
  reg [3:0] reset_count = 4'd0;
  always @(posedge clk) begin
    if (!locked) reset_count <= 4'd0;
    else if (reset_count != 4'd15) reset_count <= reset_count + 4'd1;
  end
  wire rst = reset_count != 4'd15;

`ifdef VERILATOR
  assign dvi_clk = !clk;
`else
  SB_IO #(.PIN_TYPE(6'b010000)) dvi_clock_pin (  // DDR output: 0 after the rising edge, 1 after the falling
    .PACKAGE_PIN(dvi_clk),
    .OUTPUT_CLK(clk),
    .D_OUT_0(1'b0),
    .D_OUT_1(1'b1)
  );
`endif

  wire        front_buffer;
  wire [15:0] frames_shown, bad_commands, dropped_pixels, framing_errors;

  display_board_c25 core (
    .clk(clk),
    .rst(rst),
    .rx(RX),
    .tx(TX),
    .dvi_de(dvi_de),
    .dvi_hsync(dvi_hsync),
    .dvi_vsync(dvi_vsync),
    .dvi_r(dvi_r),
    .dvi_g(dvi_g),
    .dvi_b(dvi_b),
    .front_buffer(front_buffer),
    .frames_shown(frames_shown),
    .bad_commands(bad_commands),
    .dropped_pixels(dropped_pixels),
    .framing_errors(framing_errors)
  );

  // Green: which buffer is shown (blinks as frames swap). Red: any link error so far.
  assign LEDG_N = !front_buffer;
  assign LEDR_N = !(|bad_commands | |dropped_pixels | |framing_errors);

  wire unused = &{1'b0, frames_shown};
endmodule
