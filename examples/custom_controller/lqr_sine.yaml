# The paper's sine case flown by the example plug-in's LQR (load it with --plugin libexample_lqr.so).
name: lqr_sine
duration_s: 15
model: tamami2014.yaml
physics: {plant: bullet, dt_s: 0.001, translation: locked}
controller: {type: example_lqr, q_angle: 1.0, q_rate: 0.0, r_torque: 100.0}
disturbance: {waveform: sine, amplitude_N: 0.2, frequency_Hz: 0.4, offset_m: [0.0, 0.190], frame: world}
