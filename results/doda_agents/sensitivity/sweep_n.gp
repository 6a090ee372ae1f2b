set terminal pngcairo size 800,500
set output 'results/doda_agents/sensitivity/sweep_n.png'
set xlabel 'n'
set ylabel 'score gain over baseline (aircraft)'
set title 'da+do gain, 95% CI'
set grid
set key outside right
set offsets graph 0.05, graph 0.05, 0, 0
set arrow from graph 0, first 0 to graph 1, first 0 nohead dt 2
plot '-' using 1:2:3 with yerrorlines title 'B default', '-' using 1:2:3 with yerrorlines title 'C default'
3 0.0000 0.2820
5 0.0400 0.2762
9 0.0800 0.2759
e
3 -0.9400 0.6418
5 -0.2600 0.7581
9 -0.4200 0.7074
e
