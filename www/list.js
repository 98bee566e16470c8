// A row of the panel's lists (templates, named parts): a name, a face count, small buttons.

/** An `<li>` showing `name` and `faces`, then a button per `{text, label, onClick}`. */
export function listItem(name, faces, buttons) {
  const li = document.createElement('li');
  const title = document.createElement('span');
  title.className = 'name';
  title.textContent = name;
  const count = document.createElement('span');
  count.className = 'faces';
  count.textContent = `${faces.toLocaleString('en-US')} faces`;
  li.append(title, count, ...buttons.map(({ text, label, onClick }) => {
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = text;
    button.setAttribute('aria-label', label);
    button.addEventListener('click', onClick);
    return button;
  }));
  return li;
}
