// Build step: the page's presets from docs/figures.md, so the page shows each figure's caption
// and the paragraphs that explain it from the one document that holds them.
// Usage: node figure-notes.mjs docs/figures.md out/figures.json
//
// A figure's section is a heading "## Figure N..." or "### Figure N" (or "## The workstation");
// its caption is the section's block quote, its notes the prose paragraphs after the image
// marker (<!-- image: NAME -->), without tables, code and pictures. NAME is the scene's file name.
import { readFileSync, writeFileSync } from 'node:fs';

const [, , input, output] = process.argv;
const lines = readFileSync(input, 'utf8').split('\n');

function escapeHtml(text) {
  return text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
}

// The inline markdown the document uses: `code`, **bold**, [text](link) (kept as its text).
function inline(text) {
  return escapeHtml(text)
    .replace(/`([^`]+)`/g, '<code>$1</code>')
    .replace(/\*\*([^*]+)\*\*/g, '<b>$1</b>')
    .replace(/\[([^\]]+)\]\([^)]+\)/g, '$1');
}

function sectionStart(line) {
  const figure = line.match(/^#{2,3} (Figure (\d+)\b.*)$/);
  if (figure) return { title: figure[1], number: Number(figure[2]) };
  const workstation = line.match(/^## (The workstation\b.*)$/);
  return workstation ? { title: workstation[1], number: null } : null;
}

function readSection(start, begin) {
  const caption = [];
  const notes = [];
  let image = null;
  let paragraph = [];
  let inCode = false;
  const flush = () => {
    if (paragraph.length && image) notes.push(inline(paragraph.join(' ')));
    paragraph = [];
  };
  let i = begin;
  for (; i < lines.length && !/^#{1,3} /.test(lines[i]); ++i) {
    const line = lines[i];
    if (line.startsWith('```')) inCode = !inCode;
    const marker = line.match(/<!-- image: (\S+) -->/);
    if (marker) image = marker[1];
    if (inCode || line.startsWith('```') || marker || line.startsWith('|') || line.startsWith('![')) {
      flush();
    } else if (line.startsWith('>')) {
      if (!image) caption.push(line.replace(/^>\s?/, ''));
    } else if (line.trim() === '') {
      flush();
    } else {
      paragraph.push(line.trim());
    }
  }
  flush();
  return { end: i, figure: { id: image, scene: `${image}.surf`, title: start.title,
                             caption: inline(caption.join(' ').trim()), notes } };
}

const figures = [];
for (let i = 0; i < lines.length; ++i) {
  const start = sectionStart(lines[i]);
  if (!start) continue;
  const { end, figure } = readSection(start, i + 1);
  if (!figure.id) throw new Error(`${input}:${i + 1}: the section "${start.title}" has no image marker`);
  if (!figure.caption || figure.notes.length === 0) {
    throw new Error(`${input}:${i + 1}: the section "${start.title}" has no caption or no notes`);
  }
  figures.push(figure);
  i = end - 1;
}
if (figures.length !== 14) throw new Error(`${input}: expected Figures 3 to 15 and the workstation, found ${figures.length}`);
writeFileSync(output, JSON.stringify({ source: 'docs/figures.md', figures }, null, 1) + '\n');
