// Reference values of POV-Ray's pattern functions, printed with #debug.
// Run by tools/pattern_reference.sh, which writes tests/pattern_data/patterns.txt from it.
// Each line: V <name> <x> <y> <z> <value> [<value> <value>]
#version 3.7;
#include "functions.inc"
global_settings { assumed_gamma 1 }

#declare N = 48;
#declare S = seed(20261212);
// Wide points (most patterns) and unit points (patterns that are flat outside |p| <= 1).
#declare PW = array[N];
#declare PU = array[N];
#for (I, 0, N - 1)
  #declare PW[I] = <rand(S) * 20 - 10, rand(S) * 20 - 10, rand(S) * 20 - 10>;
  #declare PU[I] = <rand(S) * 3 - 1.5, rand(S) * 3 - 1.5, rand(S) * 3 - 1.5>;
#end
// A few far points for the 4096-periodic noise lattice.
#declare PW[0] = <1234.567, -2345.678, 345.6789>;
#declare PW[1] = <-0.25, 0.5, -0.75>;
#declare PW[2] = <3, -2, 1>;
// On map-entry values and integer cell boundaries.
#declare PW[3] = <0.25, -1, 2>;
#declare PW[4] = <0.8, 0, -3>;

#fopen Out "patterns.out" write
#macro P20(V) str(V, 0, 20) #end
#macro Emit(Name, Pts)
  #for (I, 0, N - 1)
    #local Q = Pts[I];
    #write(Out, "V ", Name, " ", P20(Q.x), " ", P20(Q.y), " ", P20(Q.z), " ", P20(F(Q.x, Q.y, Q.z)), "\n")
  #end
  #undef F
#end
#macro EmitRed(Name, Pts)
  #for (I, 0, N - 1)
    #local Q = Pts[I];
    #local C = F(Q.x, Q.y, Q.z);
    #write(Out, "V ", Name, " ", P20(Q.x), " ", P20(Q.y), " ", P20(Q.z), " ", P20(C.red), "\n")
  #end
  #undef F
#end
#macro EmitV(Name, Lambda, Omega, Octaves, Pts)
  #for (I, 0, N - 1)
    #local Q = Pts[I];
    #local R = vturbulence(Lambda, Omega, Octaves, Q);
    #write(Out, "V ", Name, " ", P20(Q.x), " ", P20(Q.y), " ", P20(Q.z), " ", P20(R.x), " ", P20(R.y), " ", P20(R.z), "\n")
  #end
#end

// Noise generators and vector noise.
#declare F = function { f_noise_generator(x, y, z, 1) } Emit("noise1", PW)
#declare F = function { f_noise_generator(x, y, z, 2) } Emit("noise2", PW)
#declare F = function { f_noise_generator(x, y, z, 3) } Emit("noise3", PW)
EmitV("dnoise", 2, 0.5, 1, PW)
EmitV("dturb", 2, 0.5, 6, PW)
EmitV("dturb_params", 2.3, 0.6, 4, PW)

// Patterns with default parameters.
#macro Pat(Name, Pts) Emit(Name, Pts) #end
#declare F = function { pattern { agate } } Pat("agate", PW)
#declare F = function { pattern { agate agate_turb 0.7 turbulence 0.3 octaves 4 omega 0.6 lambda 2.5 } } Pat("agate_turb", PW)
#declare F = function { pattern { boxed } } Pat("boxed", PU)
#declare F = function { pattern { brick } } Pat("brick", PW)
#declare F = function { pattern { brick brick_size <1, 0.5, 0.7> mortar 0.1 } } Pat("brick_sized", PW)
#declare F = function { pattern { bozo } } Pat("bozo", PW)
#declare F = function { pattern { bozo noise_generator 1 } } Pat("bozo_ng1", PW)
#declare F = function { pattern { bozo noise_generator 3 } } Pat("bozo_ng3", PW)
#declare F = function { pattern { bumps } } Pat("bumps", PW)
#declare F = function { pattern { spotted } } Pat("spotted", PW)
#declare F = function { pattern { cells } } Pat("cells", PW)
#declare F = function { pattern { checker } } Pat("checker", PW)
#declare F = function { pattern { crackle } } Pat("crackle", PW)
#declare F = function { pattern { crackle form <1, 0, 0> metric 1 } } Pat("crackle_form_metric1", PW)
#declare F = function { pattern { crackle form <0.5, 0.5, -0.2> metric 3 offset 0.2 } } Pat("crackle_metric3_offset", PW)
#declare F = function { pattern { crackle solid } } Pat("crackle_solid", PW)
#declare F = function { pattern { cylindrical } } Pat("cylindrical", PU)
#declare F = function { pattern { dents } } Pat("dents", PW)
#declare F = function { pattern { gradient <1, 2, 3> } } Pat("gradient", PW)
#declare F = function { pattern { granite } } Pat("granite", PW)
#declare F = function { pattern { granite noise_generator 1 } } Pat("granite_ng1", PW)
#declare F = function { pattern { granite noise_generator 3 } } Pat("granite_ng3", PW)
#declare F = function { pattern { hexagon } } Pat("hexagon", PW)
#declare F = function { pattern { leopard } } Pat("leopard", PW)
#declare F = function { pattern { mandel 25 } } Pat("mandel", PU)
#declare F = function { pattern { mandel 30 exponent 3 } } Pat("mandel3", PU)
#declare F = function { pattern { mandel 30 exponent 4 } } Pat("mandel4", PU)
#declare F = function { pattern { mandel 20 exponent 5 } } Pat("mandel5", PU)
#declare F = function { pattern { marble } } Pat("marble", PW)
#declare F = function { pattern { marble turbulence 0.5 } } Pat("marble_turb", PW)
#declare F = function { pattern { onion } } Pat("onion", PW)
#declare F = function { pattern { planar } } Pat("planar", PU)
#declare F = function { pattern { quilted } } Pat("quilted", PW)
#declare F = function { pattern { quilted control0 0.3 control1 0.8 } } Pat("quilted_controls", PW)
#declare F = function { pattern { radial } } Pat("radial", PW)
#declare F = function { pattern { ripples } } Pat("ripples", PW)
#declare F = function { pattern { ripples frequency 3 phase 0.2 } } Pat("ripples_freq", PW)
#declare F = function { pattern { spherical } } Pat("spherical", PU)
#declare F = function { pattern { spiral1 3 } } Pat("spiral1", PW)
#declare F = function { pattern { spiral2 5 turbulence 0.2 } } Pat("spiral2_turb", PW)
// square and triangular are blend-list-only patterns: read the index back through a pigment whose
// i-th colour has red = i.
#declare F = function { pigment { square rgb 0, rgb x, rgb 2 * x, rgb 3 * x } } EmitRed("square", PW)
#declare F = function { pigment { triangular rgb 0, rgb x, rgb 2 * x, rgb 3 * x, rgb 4 * x, rgb 5 * x } } EmitRed("triangular", PW)
#declare F = function { pattern { waves } } Pat("waves", PW)
#declare F = function { pattern { waves frequency 2 phase 0.1 } } Pat("waves_freq", PW)
#declare F = function { pattern { wood } } Pat("wood", PW)
#declare F = function { pattern { wood turbulence <0.1, 0.2, 0> } } Pat("wood_turb", PW)
#declare F = function { pattern { wrinkles } } Pat("wrinkles", PW)

// Noise generators 1 and 3 through turbulence and the noise-based patterns.
#declare F = function { pattern { agate noise_generator 1 } } Pat("agate_ng1", PW)
#declare F = function { pattern { agate noise_generator 3 } } Pat("agate_ng3", PW)
#declare F = function { pattern { marble turbulence 0.6 noise_generator 3 } } Pat("marble_turb_ng3", PW)
#declare F = function { pattern { spiral1 2 turbulence 0.4 noise_generator 1 } } Pat("spiral1_turb_ng1", PW)
#declare F = function { pattern { wrinkles noise_generator 1 } } Pat("wrinkles_ng1", PW)
#declare F = function { pattern { wrinkles noise_generator 3 } } Pat("wrinkles_ng3", PW)
#declare F = function { pattern { dents noise_generator 1 } } Pat("dents_ng1", PW)
#declare F = function { pattern { crackle solid noise_generator 3 } } Pat("crackle_solid_ng3", PW)
#declare F = function { pattern { bozo warp { turbulence 0.5 } noise_generator 3 } } Pat("warp_turb_ng3", PW)

// A function pattern (values above 1 wrap, negative ones wrap in the frequency step).
#declare F = function { pattern { function { x * 0.3 + y * y * 0.1 - z * 0.2 } } } Pat("function", PW)

// Wave forms, frequency and phase.
#declare F = function { pattern { gradient x sine_wave } } Pat("wave_sine", PW)
#declare F = function { pattern { gradient x triangle_wave } } Pat("wave_triangle", PW)
#declare F = function { pattern { gradient x scallop_wave } } Pat("wave_scallop", PW)
#declare F = function { pattern { gradient x cubic_wave } } Pat("wave_cubic", PW)
#declare F = function { pattern { gradient x poly_wave 2.5 } } Pat("wave_poly", PW)
#declare F = function { pattern { gradient x frequency 2.3 phase 0.37 } } Pat("freq_phase", PW)
#declare F = function { pattern { gradient x frequency -1.5 } } Pat("freq_negative", PW)
#declare F = function { pattern { bozo frequency 3 sine_wave } } Pat("bozo_freq_sine", PW)

// Turbulence, transforms and warps.
#declare F = function { pattern { bozo turbulence <0.3, 0.5, 0.7> octaves 3 omega 0.7 lambda 2.2 } } Pat("turb_classic", PW)
#declare F = function { pattern { bozo scale 2 rotate <10, 20, 30> translate <1, 2, 3> } } Pat("transforms", PW)
#declare F = function { pattern { bozo turbulence 0.4 scale 3 } } Pat("turb_then_scale", PW)
#declare F = function { pattern { gradient x scale 2 warp { turbulence 0.3 } translate 1 } } Pat("warp_turb_order", PW)
#declare F = function { pattern { bozo warp { turbulence <0.5, 0.2, 0.1> octaves 4 omega 0.4 lambda 3 } } } Pat("warp_turb", PW)
#declare F = function { pattern { gradient x warp { repeat x * 0.7 offset <0, 0.3, 0> flip x } } } Pat("warp_repeat", PW)
#declare F = function { pattern { gradient <1, 1, 0> warp { repeat y * 1.3 flip <1, 0, 1> } } } Pat("warp_repeat_flip", PW)
#declare F = function { pattern { bozo warp { black_hole <0.5, 0.2, 0>, 2 strength 1.5 falloff 3 } } } Pat("warp_black_hole", PU)
#declare F = function { pattern { bozo warp { black_hole <0, 0, 0>, 1.2 inverse } } } Pat("warp_black_hole_inverse", PU)
#declare F = function { pattern { bozo warp { black_hole <0.2, 0, 0>, 0.8 repeat <2, 2, 2> turbulence <0.3, 0.3, 0.3> } } } Pat("warp_black_hole_repeat", PW)
#declare F = function { pattern { checker warp { cylindrical } } } Pat("warp_cylindrical", PW)
#declare F = function { pattern { checker warp { cylindrical orientation y dist_exp 1 } } } Pat("warp_cylindrical_y", PW)
#declare F = function { pattern { gradient <1, 1, 1> warp { spherical orientation <1, 1, 0> dist_exp 0.5 } } } Pat("warp_spherical", PW)
#declare F = function { pattern { gradient <1, 2, 3> warp { toroidal major_radius 2 dist_exp 0.5 } } } Pat("warp_toroidal", PW)
#declare F = function { pattern { gradient <1, 2, 3> warp { planar y, 0.3 } } } Pat("warp_planar", PW)
// Colour maps: pigment functions give the looked-up colour (all five components).
#macro EmitC(Name, Pts)
  #for (I, 0, N - 1)
    #local Q = Pts[I];
    #local C = F(Q.x, Q.y, Q.z);
    #write(Out, "C ", Name, " ", P20(Q.x), " ", P20(Q.y), " ", P20(Q.z), " ", P20(C.red), " ", P20(C.green), " ", P20(C.blue), " ", P20(C.filter), " ", P20(C.transmit), "\n")
  #end
  #undef F
#end
#declare F = function { pigment { gradient x } } EmitC("map_default_gradient", PW)
#declare F = function { pigment { bozo } } EmitC("map_default_bozo", PW)
#declare F = function { pigment { wood } } EmitC("map_default_wood", PW)
#declare F = function { pigment { marble } } EmitC("map_default_marble", PW)
#declare F = function { pigment { agate } } EmitC("map_default_agate", PW)
#declare F = function { pigment { radial } } EmitC("map_default_radial", PW)
#declare F = function { pigment { mandel 25 } } EmitC("map_default_mandel", PU)
#declare F = function { pigment { brick } } EmitC("map_default_brick", PW)
#declare F = function { pigment { checker } } EmitC("map_default_checker", PW)
#declare F = function { pigment { hexagon } } EmitC("map_default_hexagon", PW)
#declare F = function { pigment { square } } EmitC("map_default_square", PW)
#declare F = function { pigment { triangular } } EmitC("map_default_triangular", PW)
#declare F = function { pigment { gradient x color_map { [0.1 rgbft <0.2, 0.4, 0.6, 0.1, 0.3>] [0.25 rgb 1] [0.25 rgbf <1, 0, 0, 0.5>] [0.8 rgbt <0, 0.3, 1, 0.7>] } } } EmitC("map_custom", PW)
#declare F = function { pigment { gradient y color_map { [0.3 rgb <1, 0.5, 0>] } } } EmitC("map_single", PW)

#fclose Out
