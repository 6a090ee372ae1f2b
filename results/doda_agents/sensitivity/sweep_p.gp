set terminal pngcairo size 800,500
set output 'results/doda_agents/sensitivity/sweep_p.png'
set xlabel 'p'
set ylabel 'score gain over baseline (aircraft)'
set title 'da+do gain, 95% CI'
set grid
set key outside right
set offsets graph 0.05, graph 0.05, 0, 0
set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2
plot '-' using 1:2:3 with yerrorlines title 'B default', '-' using 1:2:3 with yerrorlines title 'C default'
0.1 -0.1800 0.2826
0.2 0.0400 0.2762
0.3 0.0400 0.2930
e
0.1 -0.7600 0.8569
0.2 -0.2600 0.7581
0.3 -0.2200 0.7395
e
