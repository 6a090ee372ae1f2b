set terminal pngcairo size 800,500
set output 'results/doda_agents/sensitivity/sweep_a.png'
set xlabel 'a'
set ylabel 'score gain over baseline (aircraft)'
set title 'da+do gain, 95% CI'
set grid
set key outside right
set offsets graph 0.05, graph 0.05, 0, 0
set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2
set logscale x
plot '-' using 1:2:3 with yerrorlines title 'B default', '-' using 1:2:3 with yerrorlines title 'C default'
0.01 -0.0200 0.2291
0.02 0.0800 0.2027
0.05 0.0600 0.2423
0.1 0.0400 0.2762
0.2 0.0000 0.4296
e
0.01 0.4200 0.6364
0.02 0.4800 0.6605
0.05 0.1800 0.6818
0.1 -0.2600 0.7581
0.2 -0.4200 0.7208
e
