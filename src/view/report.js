// The benchmark report's script (docs/viewer.md "Benchmark report"): one horizontal chart per quantity, a
// row per planner, so that 28 planners stay readable (the charts grow with the number of planners).
(function () {
    'use strict';

    const data = JSON.parse(document.getElementById('crplan-data').textContent);
    const planners = data.planners;
    const names = planners.map((p) => p.planner);
    const rowHeight = 20; // px per planner
    const chartFrame = 130; // px of title, legend and axis around the rows
    const colours = { solved: '#2ca02c', failed: '#c8c8c8', crashed: '#d62728', time: 'rgba(31, 119, 180, 0.55)',
                      range: '#c6dbef', quartiles: '#4a90c8', median: '#000000' };

    document.getElementById('title').textContent = data.title;

    // A chart's canvas in a box as tall as its rows need.
    function canvasIn(container, rows) {
        const box = document.createElement('div');
        box.style.height = (Math.max(rows, 3) * rowHeight + chartFrame) + 'px';
        box.style.position = 'relative';
        const canvas = document.createElement('canvas');
        box.appendChild(canvas);
        container.appendChild(box);
        return canvas;
    }

    function chart(container, title, config) {
        config.options = Object.assign({ indexAxis: 'y', responsive: true, maintainAspectRatio: false,
                                         animation: false }, config.options);
        config.options.plugins = Object.assign({ title: { display: true, text: title } }, config.options.plugins);
        return new Chart(canvasIn(container, names.length), config);
    }

    // The q-quantile of sorted values, linearly interpolated.
    function quantile(sorted, q) {
        const at = q * (sorted.length - 1), below = Math.floor(at);
        return below + 1 < sorted.length ? sorted[below] + (at - below) * (sorted[below + 1] - sorted[below])
                                         : sorted[below];
    }

    // Every planner named on its row, rows kept off the chart's edges.
    const plannerAxis = { type: 'category', labels: names, offset: true, ticks: { autoSkip: false } };

    // Runs solved, failed and crashed, stacked.
    chart(document.getElementById('outcome-chart'), 'runs solved / failed / crashed', {
        type: 'bar',
        data: { labels: names, datasets: [
            { label: 'solved', data: planners.map((p) => p.solved), backgroundColor: colours.solved },
            { label: 'failed', data: planners.map((p) => p.runs - p.solved - p.crashed),
              backgroundColor: colours.failed },
            { label: 'crashed', data: planners.map((p) => p.crashed), backgroundColor: colours.crashed },
        ] },
        options: { scales: { x: { stacked: true, title: { display: true, text: 'runs' } },
                             y: Object.assign({ stacked: true }, plannerAxis) } },
    });

    // Each solved run's time as a dot on its planner's row, the median as a bar.
    const timePoints = [], timeMedians = [];
    planners.forEach((p) => {
        for (const t of p.solveTimes)
            timePoints.push({ x: t, y: p.planner });
        if (p.solveTimes.length > 0)
            timeMedians.push({ x: quantile([...p.solveTimes].sort((a, b) => a - b), 0.5), y: p.planner });
    });
    chart(document.getElementById('time-chart'), 'time to solve (solved runs)', {
        type: 'scatter',
        data: { datasets: [
            { label: 'run', data: timePoints, backgroundColor: colours.time, pointRadius: 2.5 },
            { label: 'median', data: timeMedians, backgroundColor: colours.median, pointStyle: 'line', pointRadius: 7,
              rotation: 90, borderColor: colours.median, borderWidth: 2 },
        ] },
        options: { scales: { x: { type: 'logarithmic', title: { display: true, text: 's' }, ticks: { maxRotation: 0 } },
                             y: plannerAxis } },
    });

    // Per path measure: min–max and quartiles as floating bars, the median as a mark.
    const measureNames = [...new Set(planners.flatMap((p) => Object.keys(p.measures)))].sort();
    const measureCharts = document.getElementById('measure-charts');
    const medians = []; // per measure chart, the median marks drawn (for the browser tests)
    for (const measure of measureNames) {
        const spread = planners.map((p) => {
            const values = [...(p.measures[measure] || [])].sort((a, b) => a - b);
            return values.length === 0 ? null : [0, 0.25, 0.5, 0.75, 1].map((q) => quantile(values, q));
        });
        const box = document.createElement('div');
        box.className = 'chart';
        measureCharts.appendChild(box);
        const drawn = chart(box, measure, {
            type: 'bar',
            data: { labels: names, datasets: [
                { label: 'min–max', data: spread.map((s) => s && [s[0], s[4]]), backgroundColor: colours.range,
                  grouped: false, barPercentage: 0.5 },
                { label: 'quartiles', data: spread.map((s) => s && [s[1], s[3]]), backgroundColor: colours.quartiles,
                  grouped: false, barPercentage: 0.9 },
                // Points only where a planner solved: Chart.js reads a scatter's data as objects only
                // when the first is one, and fails on a null after it.
                { label: 'median', type: 'scatter',
                  data: spread.flatMap((s, i) => (s ? [{ x: s[2], y: names[i] }] : [])),
                  backgroundColor: colours.median, pointStyle: 'line', pointRadius: 7, rotation: 90,
                  borderColor: colours.median, borderWidth: 2 },
            ] },
            options: { scales: { y: plannerAxis } },
        });
        medians.push(drawn.getDatasetMeta(2).data.length);
    }

    // Per family of a problem-set benchmark: a table of the planners' results and their success rates.
    const median = (values) => values.length === 0 ? null : quantile([...values].sort((a, b) => a - b), 0.5);
    const fixed = (value, digits) => value === null ? '–' : value.toFixed(digits);
    const families = data.families || [];
    const familySection = document.getElementById('families');
    for (const family of families) {
        const heading = document.createElement('h2');
        heading.textContent = 'Family ' + family.family + ' (' + family.problems + ' problems)';
        familySection.appendChild(heading);
        const table = document.createElement('table');
        table.className = 'family';
        table.dataset.family = family.family;
        const header = table.insertRow();
        for (const text of ['planner', 'solved', 'success', 'median time (s)', 'median η1', 'median η4'])
            header.appendChild(Object.assign(document.createElement('th'), { textContent: text }));
        for (const p of family.planners) {
            const row = table.insertRow();
            const t = median(p.solveTimes);
            for (const text of [p.planner, p.solved + '/' + p.runs, fixed(p.runs ? 100 * p.solved / p.runs : null, 0) + ' %',
                                fixed(t, 3), fixed(median(p.measures.eta1 || []), 1), fixed(median(p.measures.eta4 || []), 1)])
                row.insertCell().textContent = text;
        }
        familySection.appendChild(table);
        const box = document.createElement('div');
        box.className = 'chart';
        familySection.appendChild(box);
        chart(box, family.family + ': share of runs solved', {
            type: 'bar',
            data: { labels: names, datasets: [
                { label: 'solved', backgroundColor: colours.solved,
                  data: names.map((n) => { const p = family.planners.find((q) => q.planner === n);
                                           return p && p.runs ? p.solved / p.runs : 0; }) },
            ] },
            options: { scales: { x: { min: 0, max: 1, title: { display: true, text: 'share solved' } }, y: plannerAxis } },
        });
    }

    // What the browser tests read: how much the charts hold.
    const probe = document.createElement('pre');
    probe.id = 'crplan-probe';
    probe.style.display = 'none';
    probe.textContent = JSON.stringify({ planners: names.length, runs: planners.reduce((n, p) => n + p.runs, 0),
                                         charts: 2 + measureNames.length + families.length, medians,
                                         families: families.map((f) => f.family) });
    document.body.appendChild(probe);
})();
